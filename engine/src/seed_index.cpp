#include "seed_index.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cvtmesh {

namespace {
constexpr double kSeedsPerBin = 2;  // measured: 1 and 4 were 10-30% slower
}

SeedIndex::SeedIndex(const std::vector<Vec3>& seeds) : seeds_(seeds) {
  const std::size_t n = seeds.size();
  Box box = Box::empty();
  for (const Vec3& s : seeds) box.extend(s);
  if (n == 0) box = Box{};
  lo_ = box.lo;
  const Vec3 extent = box.hi - box.lo;
  // Bins of about kSeedsPerBin seeds, at most 4 n + 8 of them (a flat or
  // degenerate cloud has no volume to share).
  h_ = std::cbrt(extent.prod() * kSeedsPerBin / std::max<std::size_t>(n, 1));
  if (!(h_ > 0)) h_ = std::max(extent.maxCoeff(), 1.0) / std::cbrt(static_cast<double>(n) + 1);
  auto bins = [&] {
    double total = 1;
    for (int a = 0; a < 3; ++a) total *= std::max(1.0, std::ceil(extent[a] / h_));
    return total;
  };
  while (bins() > 4.0 * static_cast<double>(n) + 8) h_ *= 1.25;
  for (int a = 0; a < 3; ++a) n_[a] = std::max(1, static_cast<int>(std::ceil(extent[a] / h_)));
  std::vector<int> bin(n);
  first_.assign(static_cast<std::size_t>(n_[0]) * n_[1] * n_[2] + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto b = bin_of(seeds[i]);
    bin[i] = index(b[0], b[1], b[2]);
    ++first_[bin[i] + 1];
  }
  for (std::size_t b = 1; b < first_.size(); ++b) first_[b] += first_[b - 1];
  std::vector<int> fill(first_.begin(), first_.end() - 1);
  point_.resize(n);
  id_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const int k = fill[bin[i]]++;
    point_[k] = seeds[i];
    id_[k] = static_cast<int>(i);
  }
}

std::array<int, 3> SeedIndex::bin_of(const Vec3& y) const {
  std::array<int, 3> b;
  for (int a = 0; a < 3; ++a) b[a] = std::clamp(static_cast<int>((y[a] - lo_[a]) / h_), 0, n_[a] - 1);
  return b;
}

double SeedIndex::ring(int i, int r, std::vector<std::pair<double, int>>& out) const {
  const Vec3& x = seeds_[i];
  const auto c = bin_of(x);
  auto add_row = [&](int y, int z, int x0, int x1) {
    const int row = index(0, y, z);
    for (int k = first_[row + x0]; k < first_[row + x1 + 1]; ++k) out.emplace_back((point_[k] - x).squaredNorm(), id_[k]);
  };
  const int x0 = std::max(0, c[0] - r), x1 = std::min(n_[0] - 1, c[0] + r);
  for (int z = std::max(0, c[2] - r); z <= std::min(n_[2] - 1, c[2] + r); ++z)
    for (int y = std::max(0, c[1] - r); y <= std::min(n_[1] - 1, c[1] + r); ++y) {
      if (std::abs(z - c[2]) == r || std::abs(y - c[1]) == r) {
        add_row(y, z, x0, x1);  // a whole row of the ring's shell
      } else {
        if (c[0] - r >= 0) add_row(y, z, c[0] - r, c[0] - r);
        if (c[0] + r < n_[0] && r > 0) add_row(y, z, c[0] + r, c[0] + r);
      }
    }
  // Every seed nearer to x than the block of bins' nearest side inside the
  // grid has been given (a side on the grid's edge has none beyond it).
  double certified = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (c[a] - r > 0) certified = std::min(certified, x[a] - (lo_[a] + (c[a] - r) * h_));
    if (c[a] + r < n_[a] - 1) certified = std::min(certified, lo_[a] + (c[a] + r + 1) * h_ - x[a]);
  }
  certified = std::max(certified, 0.0);
  return certified * certified;
}

}  // namespace cvtmesh
