#include "cvtmesh/engine/sampling.hpp"

#include <algorithm>
#include <random>

namespace cvtmesh {

namespace {

// A uniform point in a tetrahedron (Rocchini & Cignoni's folding of the cube).
Vec3 uniform_in_tet(const std::array<Vec3, 4>& c, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  double s = u(rng), t = u(rng), v = u(rng);
  if (s + t > 1) s = 1 - s, t = 1 - t;
  if (t + v > 1) {
    const double tmp = v;
    v = 1 - s - t;
    t = 1 - tmp;
  } else if (s + t + v > 1) {
    const double tmp = v;
    v = s + t + v - 1;
    s = 1 - t - tmp;
  }
  return c[0] + s * (c[1] - c[0]) + t * (c[2] - c[0]) + v * (c[3] - c[0]);
}

}  // namespace

std::vector<Vec3> sample_seeds(const Domain& domain, const Field& field, int n, std::uint64_t seed) {
  const auto& tets = domain.tets();
  std::vector<double> bound(tets.size()), cumulative(tets.size());
  double total = 0;
  for (std::size_t t = 0; t < tets.size(); ++t) {
    const auto c = domain.tet_corners(static_cast<int>(t));
    const Vec3 g = 0.25 * (c[0] + c[1] + c[2] + c[3]);
    double m = field.density(g);
    for (const Vec3& v : c) m = std::max({m, field.density(v), field.density(0.5 * (v + g))});
    bound[t] = 1.5 * m;  // safety factor over the sampled maximum
    total += tet_volume(c[0], c[1], c[2], c[3]) * bound[t];
    cumulative[t] = total;
  }
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Vec3> seeds;
  seeds.reserve(n);
  while (static_cast<int>(seeds.size()) < n) {
    const double r = u(rng) * total;
    const std::size_t t = std::min<std::size_t>(
        std::upper_bound(cumulative.begin(), cumulative.end(), r) - cumulative.begin(), tets.size() - 1);
    const Vec3 y = uniform_in_tet(domain.tet_corners(static_cast<int>(t)), rng);
    if (u(rng) * bound[t] < field.density(y)) seeds.push_back(y);
  }
  return seeds;
}

std::vector<Vec3> sample_seeds(const Box& box, const Field& field, int n, std::uint64_t seed) {
  double bound = 0;
  const int g = 16;
  for (int i = 0; i <= g; ++i)
    for (int j = 0; j <= g; ++j)
      for (int k = 0; k <= g; ++k) {
        const Vec3 t(double(i) / g, double(j) / g, double(k) / g);
        bound = std::max(bound, field.density(box.lo + t.cwiseProduct(box.hi - box.lo)));
      }
  bound *= 1.5;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Vec3> seeds;
  seeds.reserve(n);
  while (static_cast<int>(seeds.size()) < n) {
    const Vec3 t(u(rng), u(rng), u(rng));
    const Vec3 y = box.lo + t.cwiseProduct(box.hi - box.lo);
    if (u(rng) * bound < field.density(y)) seeds.push_back(y);
  }
  return seeds;
}

}  // namespace cvtmesh
