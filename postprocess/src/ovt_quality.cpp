#include "cvtmesh/postprocess/ovt_quality.hpp"

#include <algorithm>
#include <cmath>

#include "cvtmesh/engine/parallel.hpp"

namespace cvtmesh {

namespace {

Histogram histogram(const std::string& name, const std::vector<double>& v, int bins) {
  Histogram h;
  h.name = name;
  if (v.empty()) return h;
  h.min = *std::min_element(v.begin(), v.end());
  h.max = *std::max_element(v.begin(), v.end());
  double sum = 0;
  for (double x : v) sum += x;
  h.mean = sum / v.size();
  const double width = (h.max - h.min) / bins;
  for (int b = 0; b <= bins; ++b) h.edges.push_back(h.min + b * width);
  h.counts.assign(bins, 0);
  for (double x : v) ++h.counts[width > 0 ? std::min(bins - 1, static_cast<int>((x - h.min) / width)) : 0];
  return h;
}

// The largest ||H(a) - H(b)||_F over pairs of the points.
double largest_variation(const std::vector<Mat3>& H) {
  double worst = 0;
  for (std::size_t a = 0; a < H.size(); ++a)
    for (std::size_t b = a + 1; b < H.size(); ++b) worst = std::max(worst, (H[a] - H[b]).norm());
  return worst;
}

}  // namespace

OvtQuality assess_ovt_quality(const PolyMesh& mesh, const std::vector<Vec3>& seeds,
                              const std::vector<double>& cell_volume, const ConvexFunction& f, const Domain& domain,
                              const std::function<double(const Vec3&)>& rho, int bins) {
  const int cells = mesh.cell_count();
  // The domain's total variation, from at most 2,000 of its points (a pair test).
  std::vector<Mat3> domain_H;
  const std::size_t stride = std::max<std::size_t>(1, domain.points().size() / 2000);
  for (std::size_t k = 0; k < domain.points().size(); k += stride) domain_H.push_back(f.hessian(domain.points()[k]));
  const double total = std::max(largest_variation(domain_H), 1e-300);

  const auto faces = mesh.cell_faces();
  std::vector<double> variation(cells), shape(cells), modified(cells);
  parallel_for(cells, [&](std::size_t c) {
    thread_local std::vector<int> ids;
    thread_local std::vector<Vec3> sample;
    thread_local std::vector<Mat3> H;
    ids.clear();
    for (int face : faces[c]) ids.insert(ids.end(), mesh.face_begin(face), mesh.face_begin(face) + mesh.face_size(face));
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    sample.clear();
    for (int v : ids) sample.push_back(mesh.points[v]);
    sample.push_back(seeds[mesh.cell_seed[c]]);
    H.clear();
    Mat3 mean = Mat3::Zero();
    double rho_mean = 0;
    for (const Vec3& y : sample) {
      H.push_back(f.hessian(y));
      mean += H.back();
      rho_mean += rho ? rho(y) : 1.0;
    }
    mean /= static_cast<double>(sample.size());
    rho_mean /= static_cast<double>(sample.size());
    variation[c] = largest_variation(H) / total;
    double diameter2 = 0;  // in the metric H-bar
    for (std::size_t a = 0; a < sample.size(); ++a)
      for (std::size_t b = a + 1; b < sample.size(); ++b) {
        const Vec3 d = sample[a] - sample[b];
        diameter2 = std::max(diameter2, d.dot(mean * d));
      }
    const double det = std::max(mean.determinant(), 0.0), volume = cell_volume[c];
    shape[c] = std::sqrt(diameter2) / std::cbrt(std::sqrt(det) * volume);                   // eq. (18)
    modified[c] = std::pow(rho_mean * rho_mean * rho_mean * det, 1.0 / 5.0) * volume;       // eq. (19), (23)
  });
  double mean_modified = 0;
  for (double m : modified) mean_modified += m;
  mean_modified /= std::max(cells, 1);
  for (double& m : modified) m /= mean_modified;

  OvtQuality q;
  q.histograms = {histogram("hessian_variation", variation, bins), histogram("metric_shape_ratio", shape, bins),
                  histogram("modified_volume", modified, bins)};
  q.cell_data = {{"hessian_variation", variation}, {"metric_shape_ratio", shape}, {"modified_volume", modified}};
  if (cells > 0) {
    q.hessian_variation_within =
        static_cast<double>(std::count_if(variation.begin(), variation.end(), [](double v) { return v <= OvtQuality::gamma; })) / cells;
    q.shape_within =
        static_cast<double>(std::count_if(shape.begin(), shape.end(), [](double v) { return v <= OvtQuality::beta0; })) / cells;
    q.volume_spread = q.histograms[2].max / q.histograms[2].min;
  }
  return q;
}

}  // namespace cvtmesh
