#include "cvtmesh/engine/rvd.hpp"

#include <algorithm>
#include <stdexcept>

#include "cvtmesh/engine/error.hpp"
#include "cvtmesh/engine/tolerances.hpp"

namespace cvtmesh {

RestrictedDiagram::RestrictedDiagram(const Region& region, const std::vector<Vec3>& seeds, Cutting cutting)
    : RestrictedDiagram(region, seeds, delaunay_neighbours(seeds), cutting) {}

RestrictedDiagram::RestrictedDiagram(const Region& region, const std::vector<Vec3>& seeds,
                                     std::optional<PowerSites> power, Cutting cutting)
    : RestrictedDiagram(region, seeds, power ? regular_neighbours(*power) : delaunay_neighbours(seeds), cutting,
                        power) {}

RestrictedDiagram::RestrictedDiagram(const Region& region, const std::vector<Vec3>& seeds, const CellEnergy& energy)
    : RestrictedDiagram(region, seeds, energy.power_sites(seeds), energy.cutting()) {}

RestrictedDiagram::RestrictedDiagram(const Region& region, const std::vector<Vec3>& seeds, Neighbours neighbours,
                                     Cutting cutting, std::optional<PowerSites> power)
    : region_(region), seeds_(seeds), power_(std::move(power)), neighbours_(std::move(neighbours)), cutting_(cutting) {
  if (power_ && power_->point.size() != seeds.size()) throw std::logic_error("a power diagram needs one site per seed");
  if (cutting_ == Cutting::Tetrahedra && region_.is_box())
    throw InputError("cells can be cut by VOI tetrahedra only in a tetrahedral VOI, not in a box region");
  if (region_.is_box()) {
    start_ = ConvexCell::box(region_.box);
  } else if (region_.domain->is_convex()) {
    start_ = region_.domain->hull();
  } else {
    Box big = region_.domain->bounding_box();
    const double margin = 0.05 * big.diagonal();
    big.lo -= Vec3::Constant(margin);
    big.hi += Vec3::Constant(margin);
    start_ = ConvexCell::box(big);
  }
}

// Cuts `start` by the bisectors of seed i's Delaunay neighbours, nearest
// first; a neighbour farther than twice the cell's radius cannot cut it
// (the security radius of Levy and Bonneel), so the loop stops there.
ConvexCell RestrictedDiagram::voronoi_cell(int i, const ConvexCell& start) const {
  const Vec3& xi = seeds_[i];
  thread_local std::vector<std::pair<double, int>> order;
  order.clear();
  for (const int* k = neighbours_.begin(i); k != neighbours_.end(i); ++k)
    order.emplace_back((seeds_[*k] - xi).squaredNorm(), *k);
  std::sort(order.begin(), order.end());
  ConvexCell cell = start;
  if (neighbours_.count(i) == 0 && seeds_.size() > 1) {
    // A duplicate seed: its twin owns the cell.
    for (std::size_t j = 0; j < seeds_.size(); ++j)
      if (static_cast<int>(j) != i && seeds_[j] == xi) return ConvexCell();
  }
  auto radius2 = [&] {
    double r2 = 0;
    for (int v = 0; v < cell.vertex_count(); ++v) r2 = std::max(r2, (cell.vertex(v) - xi).squaredNorm());
    return r2;
  };
  double r2 = radius2();  // changes only when a clip cuts the cell
  for (const auto& [d2, k] : order) {
    if (d2 > 4 * r2) break;
    const ClipResult cut = cell.clip(bisector(xi, seeds_[k]), PlaneTag::bisector(k));
    if (cut == ClipResult::Vanished) break;
    if (cut == ClipResult::Clipped) r2 = radius2();
  }
  return cell;
}

// Cuts `start` by the power bisectors of every power neighbour of site i (a
// power cell need not contain its site, so no radius bounds the neighbours
// that cut it). A hidden or duplicate site has no neighbour and no cell.
ConvexCell RestrictedDiagram::power_cell(int i, const ConvexCell& start) const {
  if (neighbours_.count(i) == 0 && seeds_.size() > 1) return ConvexCell();
  ConvexCell cell = start;
  for (const int* k = neighbours_.begin(i); k != neighbours_.end(i); ++k)
    if (cell.clip(power_bisector(*power_, i, *k), PlaneTag::bisector(*k)) == ClipResult::Vanished) break;
  return cell;
}

// Does any boundary triangle meet (or touch) the cell? Each candidate
// triangle is clipped by the cell's bisector planes, with a touching tolerance.
bool RestrictedDiagram::touches_boundary(const ConvexCell& cell) const {
  const Domain& d = *region_.domain;
  const double eps = tol::touch_rel * d.diagonal();
  Box q = cell.bounding_box();
  q.lo -= Vec3::Constant(eps);
  q.hi += Vec3::Constant(eps);
  bool touches = false;
  thread_local std::vector<Vec3> poly, next;
  d.boundary_tree().query(q, [&](int tri) {
    if (touches) return;
    const auto& t = d.boundary_triangles()[tri];
    poly = {d.points()[t[0]], d.points()[t[1]], d.points()[t[2]]};
    for (int f = 0; f < cell.face_count() && !poly.empty(); ++f) {
      if (cell.face_tag(f).kind() != PlaneKind::Bisector) continue;
      const Plane& pl = cell.face_plane(f);
      const double slack = eps * pl.n.norm();
      next.clear();
      for (std::size_t k = 0; k < poly.size(); ++k) {
        const Vec3 &a = poly[k], &b = poly[(k + 1) % poly.size()];
        const double da = pl.eval(a) - slack, db = pl.eval(b) - slack;
        if (da <= 0) next.push_back(a);
        if ((da <= 0) != (db <= 0)) next.push_back(a + da / (da - db) * (b - a));
      }
      poly.swap(next);
    }
    touches = !poly.empty();
  });
  return touches;
}

// Each VOI tetrahedron near the cell, cut by the cell's bisectors.
void RestrictedDiagram::split_by_tetrahedra(const ConvexCell& c, std::vector<ConvexCell>& pieces) const {
  const Domain& d = *region_.domain;
  d.tet_tree().query(c.bounding_box(), [&](int t) {
    const auto& f = d.tet_faces(t);
    ConvexCell piece = ConvexCell::tetrahedron(
        d.tet_corners(t), {PlaneTag::tet_face(f[0]), PlaneTag::tet_face(f[1]),
                           PlaneTag::tet_face(f[2]), PlaneTag::tet_face(f[3])});
    piece.set_source(t);
    for (int k = 0; k < c.face_count(); ++k) {
      if (c.face_tag(k).kind() != PlaneKind::Bisector) continue;
      if (piece.clip(c.face_plane(k), c.face_tag(k)) == ClipResult::Vanished) return;
    }
    pieces.push_back(std::move(piece));
  });
}

void RestrictedDiagram::cell(int i, std::vector<ConvexCell>& pieces) const {
  pieces.clear();
  ConvexCell c = power_ ? power_cell(i, start_) : voronoi_cell(i, start_);
  if (c.empty()) return;
  if (cutting_ == Cutting::Tetrahedra) return split_by_tetrahedra(c, pieces);
  if (region_.is_box() || region_.domain->is_convex()) {
    pieces.push_back(std::move(c));
    return;
  }
  const Domain& d = *region_.domain;
  if (!touches_boundary(c)) {
    const Vec3& xi = seeds_[i];
    const Vec3 probe = start_.bounding_box().contains(xi) ? xi : c.vertex_mean();
    if (d.locate(probe) >= 0) pieces.push_back(std::move(c));
    return;
  }
  split_by_tetrahedra(c, pieces);
}

}  // namespace cvtmesh
