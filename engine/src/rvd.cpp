#include "cvtmesh/engine/rvd.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "cvtmesh/engine/error.hpp"
#include "cvtmesh/engine/spatial_order.hpp"
#include "cvtmesh/engine/tolerances.hpp"
#include "dual_cell.hpp"
#include "seed_index.hpp"

namespace cvtmesh {

namespace {
VoronoiDiagram diagram_of(const std::vector<Vec3>& seeds, const std::optional<PowerSites>& power) {
  if (power) return {regular_neighbours(*power), {}};
  return voronoi_diagram(seeds);
}
}  // namespace

RestrictedDiagram::RestrictedDiagram(const Region& region, const std::vector<Vec3>& seeds, Cutting cutting)
    : RestrictedDiagram(region, seeds, voronoi_diagram(seeds), cutting) {}

RestrictedDiagram::RestrictedDiagram(const Region& region, const std::vector<Vec3>& seeds,
                                     std::optional<PowerSites> power, Cutting cutting)
    : RestrictedDiagram(region, seeds, diagram_of(seeds, power), cutting, power) {}

RestrictedDiagram::RestrictedDiagram(const Region& region, const std::vector<Vec3>& seeds, const CellEnergy& energy)
    : RestrictedDiagram(region, seeds, energy.power_sites(seeds), energy.cutting()) {}

RestrictedDiagram::RestrictedDiagram(const Region& region, const std::vector<Vec3>& seeds, Neighbours neighbours,
                                     Cutting cutting, std::optional<PowerSites> power)
    : RestrictedDiagram(region, seeds, VoronoiDiagram{std::move(neighbours), {}}, cutting, std::move(power)) {}

RestrictedDiagram::RestrictedDiagram(const Region& region, const std::vector<Vec3>& seeds, VoronoiDiagram diagram,
                                     Cutting cutting, std::optional<PowerSites> power)
    : region_(region),
      seeds_(seeds),
      power_(std::move(power)),
      neighbours_(std::move(diagram.neighbours)),
      dual_(std::move(diagram.vertices)),
      cutting_(cutting) {
  if (power_ && power_->point.size() != seeds.size()) throw std::logic_error("a power diagram needs one site per seed");
  set_start();
}

RestrictedDiagram::RestrictedDiagram(const Region& region, const std::vector<Vec3>& seeds, FromNearestSeeds,
                                     Cutting cutting)
    : region_(region),
      seeds_(seeds),
      nearest_(std::make_shared<const SeedIndex>(seeds)),
      order_(hilbert_order(seeds)),
      cutting_(cutting) {
  set_start();
  auto dual = std::make_shared<DualCell>();
  if (dual->build(start_)) start_dual_ = std::move(dual);
}

void RestrictedDiagram::set_start() {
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
  start_diagonal_ = start_.bounding_box().diagonal();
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

namespace {
double radius2(const ConvexCell& cell, const Vec3& x) {
  double r2 = 0;
  for (int v = 0; v < cell.vertex_count(); ++v) r2 = std::max(r2, (cell.vertex(v) - x).squaredNorm());
  return r2;
}
double radius2(const DualCell& cell, const Vec3& x) { return cell.radius2(x); }
bool failed(const ConvexCell&) { return false; }
bool failed(const DualCell& cell) { return cell.failed(); }
}  // namespace

// Cuts `cell` by the bisectors of the seeds around seed i, nearest first,
// taking the index's rings of bins until the radius they certify passes
// twice the cell's radius: no seed farther than that can cut it (Ray et al.
// 2018's security radius). A seed beyond twice the radius is dropped at
// once, since the radius only shrinks. Of seeds at one place, the first owns
// the cell.
template <class Cell>
RestrictedDiagram::NearestCut RestrictedDiagram::cut_by_nearest(int i, Cell& cell) const {
  const Vec3& xi = seeds_[i];
  thread_local std::vector<std::pair<double, int>> pending, ready;
  pending.clear();
  double r2 = radius2(cell, xi);  // changes only when a clip cuts the cell
  for (int ring = 0;; ++ring) {
    const double certified2 = nearest_->ring(i, ring, pending);
    ready.clear();
    std::size_t kept = 0;
    for (const auto& e : pending) {
      if (e.first > 4 * r2) continue;
      if (e.first <= certified2) ready.push_back(e);
      else pending[kept++] = e;
    }
    pending.resize(kept);
    std::sort(ready.begin(), ready.end());
    for (const auto& [d2, s] : ready) {
      if (s == i) continue;
      if (d2 == 0) {
        if (s < i) return NearestCut::Duplicate;
        continue;
      }
      if (d2 > 4 * r2) return NearestCut::Complete;
      const ClipResult cut = cell.clip(bisector(xi, seeds_[s]), PlaneTag::bisector(s));
      if (failed(cell)) return NearestCut::Failed;
      if (cut == ClipResult::Vanished) return NearestCut::Complete;
      if (cut == ClipResult::Clipped) r2 = radius2(cell, xi);
    }
    if (4 * r2 <= certified2) return NearestCut::Complete;  // (certified2 is infinite once every seed is seen)
  }
}

// The cell cut as a DualCell where the region's polytope has one, and as a
// ConvexCell where it has not or where the DualCell failed.
ConvexCell RestrictedDiagram::nearest_cell(int i) const {
  ConvexCell out;
  if (start_dual_) {
    thread_local DualCell dual;
    dual.assign(*start_dual_);
    const NearestCut cut = cut_by_nearest(i, dual);
    if (cut == NearestCut::Duplicate) return out;
    if (cut == NearestCut::Complete) {
      dual.to_convex_cell(out);
      return out;
    }
    ++*fallbacks_;
  }
  out = start_;
  if (cut_by_nearest(i, out) == NearestCut::Duplicate) return ConvexCell();
  return out;
}

// Reads seed i's Voronoi cell off its Delaunay star, then cuts it by the
// planes of the polytope every cell is cut from (most cells lie inside it).
// Tetrahedron (v0, v1, v2, v3) is positively oriented; with i = v_m and
// (i, a, b, c) an even permutation of it, the Voronoi face of edge (i, a)
// runs from this tetrahedron's circumcentre to that of the next tetrahedron
// (i, a, c, .) counter-clockwise seen from a, and likewise for b and c. Each
// face's loop is chained from these arcs. False (the cell is then clipped)
// if a loop does not close.
bool RestrictedDiagram::read_cell(int i, ConvexCell& cell) const {
  static constexpr int other[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
  struct Arc {
    int face, from, to, vertex;  // faces by their place among the neighbours, vertex by its place in the star
  };
  thread_local std::vector<Arc> arc, by_face;
  thread_local std::vector<int> first, fill, loop, vertex_id;
  thread_local std::vector<int> face_of;  // by seed: its face in this cell, -1 elsewhere
  const int* nb = neighbours_.begin(i);
  const int nn = neighbours_.count(i);
  if (face_of.size() < seeds_.size()) face_of.assign(seeds_.size(), -1);
  for (int f = 0; f < nn; ++f) face_of[nb[f]] = f;
  cell.clear();
  arc.clear();
  const int* star = dual_.star_begin(i);
  const int ns = static_cast<int>(dual_.star_end(i) - star);
  bool complete = true;
  for (int s = 0; s < ns; ++s) {
    const auto& v = dual_.tetrahedron[star[s]];
    const int m = v[0] == i ? 0 : v[1] == i ? 1 : v[2] == i ? 2 : 3;
    const int a = face_of[v[other[m][0]]], b = face_of[v[other[m][1]]], c = face_of[v[other[m][2]]];
    complete &= a >= 0 && b >= 0 && c >= 0;
    arc.push_back({a, b, c, s});
    arc.push_back({b, c, a, s});
    arc.push_back({c, a, b, s});
  }
  for (int f = 0; f < nn; ++f) face_of[nb[f]] = -1;
  if (!complete) return false;
  // Arcs grouped by face (a counting sort), then each face's loop chained
  // from its arc of least `from`, and vertices numbered as the loops meet
  // them: the cell does not depend on the order of the star.
  first.assign(nn + 1, 0);
  for (const Arc& a : arc) ++first[a.face + 1];
  for (int f = 0; f < nn; ++f) first[f + 1] += first[f];
  fill.assign(first.begin(), first.end() - 1);
  by_face.resize(arc.size());
  for (const Arc& a : arc) by_face[fill[a.face]++] = a;
  vertex_id.assign(ns, -1);
  const Vec3& xi = seeds_[i];
  for (int f = 0; f < nn; ++f) {
    const Arc* begin = by_face.data() + first[f];
    const Arc* end = by_face.data() + first[f + 1];
    const int n = static_cast<int>(end - begin);
    if (n < 3) return false;
    loop.clear();
    const Arc* start = std::min_element(begin, end, [](const Arc& x, const Arc& y) { return x.from < y.from; });
    const Arc* a = start;
    for (int k = 0; k < n; ++k) {
      int& id = vertex_id[a->vertex];
      if (id < 0) id = cell.add_vertex(dual_.vertex[star[a->vertex]]);
      loop.push_back(id);
      const int to = a->to;
      a = std::find_if(begin, end, [&](const Arc& x) { return x.from == to; });
      if (a == end) return false;
    }
    if (a != start) return false;
    cell.add_face(loop.data(), n, bisector(xi, seeds_[nb[f]]), PlaneTag::bisector(nb[f]));
  }
  double r2 = 0;
  for (int v = 0; v < cell.vertex_count(); ++v) r2 = std::max(r2, (cell.vertex(v) - xi).squaredNorm());
  const double r = std::sqrt(r2);
  // Vertices far outside the region (the circumcentres of nearly flat
  // tetrahedra, as in a thin plate) would cost the cuts by its walls their
  // precision: such a cell is clipped from the region instead.
  if (r > start_diagonal_) return false;
  for (int f = 0; f < start_.face_count(); ++f) {
    const Plane& wall = start_.face_plane(f);
    if (wall.eval(xi) + wall.n.norm() * r < 0) continue;  // the cell's ball lies inside
    if (cell.clip(wall, start_.face_tag(f)) == ClipResult::Vanished) break;
  }
  return true;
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
  ConvexCell c;
  if (nearest_)
    c = nearest_cell(i);
  else if (power_)
    c = power_cell(i, start_);
  else if (!dual_.readable(i) || !read_cell(i, c))
    c = voronoi_cell(i, start_);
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
