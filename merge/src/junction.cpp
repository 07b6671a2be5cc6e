#include "cvtmesh/merge/junction.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cvtmesh/engine/delaunay.hpp"
#include "cvtmesh/engine/parallel.hpp"
#include "cvtmesh/engine/rvd.hpp"

namespace cvtmesh {

namespace {

// Centre and radius of the sphere through four points; radius infinite when flat.
std::pair<Vec3, double> circumsphere(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  Mat3 A;
  A.row(0) = (b - a).transpose();
  A.row(1) = (c - a).transpose();
  A.row(2) = (d - a).transpose();
  const Vec3 rhs(0.5 * (b - a).squaredNorm(), 0.5 * (c - a).squaredNorm(), 0.5 * (d - a).squaredNorm());
  const double det = A.determinant();
  if (std::abs(det) < 1e-300) return {a, std::numeric_limits<double>::infinity()};
  const Vec3 x = A.inverse() * rhs;
  return {a + x, x.norm()};
}

}  // namespace

Junction find_junction(const Box& parent, const std::vector<Vec3>& seeds, int axis, double cut, int band,
                       const std::optional<PowerSites>& power) {
  const int n = static_cast<int>(seeds.size());
  Triangulation dt = power ? regular_triangulation(*power) : delaunay_triangulation(seeds);
  const RestrictedDiagram rvd(Region::of_box(parent), seeds, std::move(dt.neighbours), Cutting::Boundary, power);
  const Neighbours& nb = rvd.neighbours();
  // Candidates: seeds with a Delaunay neighbour across the plane, and theirs.
  std::vector<char> candidate(n, 0);
  for (int i = 0; i < n; ++i)
    for (const int* k = nb.begin(i); k != nb.end(i); ++k)
      if ((seeds[i][axis] - cut) * (seeds[*k][axis] - cut) <= 0) {
        candidate[i] = 1;
        for (const int* m = nb.begin(i); m != nb.end(i); ++m) candidate[*m] = 1;
        break;
      }
  std::vector<char> touches(n, 0);
  parallel_for(n, [&](std::size_t i) {
    if (!candidate[i]) return;
    thread_local std::vector<ConvexCell> pieces;
    rvd.cell(static_cast<int>(i), pieces);
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& c : pieces)
      for (int v = 0; v < c.vertex_count(); ++v) {
        lo = std::min(lo, c.vertex(v)[axis]);
        hi = std::max(hi, c.vertex(v)[axis]);
      }
    touches[i] = lo <= cut && hi >= cut;
  });
  Junction j;
  std::vector<int> level(n, -1);  // 0: V-bar, 1: V1, 2: V2
  for (int i = 0; i < n; ++i)
    if (touches[i]) j.moving.push_back(i), level[i] = 0;
  for (int ring = 0; ring < band; ++ring) {  // the band: V-bar grown by whole rings
    const std::size_t inner = j.moving.size();
    for (std::size_t m = 0; m < inner; ++m)
      for (const int* k = nb.begin(j.moving[m]); k != nb.end(j.moving[m]); ++k)
        if (level[*k] < 0) level[*k] = 0, j.moving.push_back(*k);
  }
  std::sort(j.moving.begin(), j.moving.end());
  for (int i : j.moving)
    for (const int* k = nb.begin(i); k != nb.end(i); ++k)
      if (level[*k] < 0) level[*k] = 1, j.ring1.push_back(*k);
  for (int i : j.ring1)
    for (const int* k = nb.begin(i); k != nb.end(i); ++k)
      if (level[*k] < 0) level[*k] = 2, j.ring2.push_back(*k);
  std::sort(j.ring1.begin(), j.ring1.end());
  std::sort(j.ring2.begin(), j.ring2.end());

  // Circumspheres of tetrahedra without a V-bar vertex, touching V1 or V2,
  // indexed by vertex so that each junction seed looks at those around its ring.
  std::vector<std::vector<int>> around(n);
  std::vector<std::pair<Vec3, double>> sphere;
  for (const auto& t : dt.tetrahedra) {
    bool has_moving = false, has_ring = false;
    for (int v : t) has_moving |= level[v] == 0, has_ring |= level[v] > 0;
    if (has_moving || !has_ring) continue;
    const int id = static_cast<int>(sphere.size());
    sphere.push_back(circumsphere(seeds[t[0]], seeds[t[1]], seeds[t[2]], seeds[t[3]]));
    for (int v : t) around[v].push_back(id);
  }
  j.ball_radius.resize(j.moving.size());
  parallel_for(j.moving.size(), [&](std::size_t m) {
    const int i = j.moving[m];
    double r = std::numeric_limits<double>::infinity();
    auto visit = [&](int v) {
      for (int s : around[v]) r = std::min(r, (seeds[i] - sphere[s].first).norm() - sphere[s].second);
    };
    for (const int* k = nb.begin(i); k != nb.end(i); ++k) {
      visit(*k);
      for (const int* q = nb.begin(*k); q != nb.end(*k); ++q) visit(*q);
    }
    // A seed is a vertex of the triangulation, outside every circumsphere: r >= 0
    // up to rounding; with no constraint nearby the ball is the parent box.
    j.ball_radius[m] = std::isfinite(r) ? std::max(r, 0.0) : parent.diagonal();
  });
  return j;
}

}  // namespace cvtmesh
