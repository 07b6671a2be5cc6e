#include "cvtmesh/postprocess/build_mesh.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <unordered_map>

#include "cvtmesh/engine/error.hpp"
#include "cvtmesh/engine/parallel.hpp"
#include "cvtmesh/engine/rvd.hpp"
#include "cvtmesh/postprocess/boundary_facets.hpp"
#include "cvtmesh/postprocess/cell_geometry.hpp"
#include "cvtmesh/postprocess/quality.hpp"

namespace cvtmesh {

namespace {

// A vertex's name: the sorted atoms of the planes it lies on.
// Atom kinds (low 3 bits): seed, wall, VOI face, VOI edge, VOI point.
enum Atom : std::int64_t { kSeed = 0, kWall = 1, kFace = 2, kEdge = 3, kPoint = 4 };
constexpr int kMaxAtoms = 8;
using Key = std::array<std::int64_t, kMaxAtoms>;
constexpr std::int64_t kNone = std::numeric_limits<std::int64_t>::max();

std::int64_t atom(Atom kind, std::int64_t id) { return id * 8 + kind; }
std::int64_t edge_id(int a, int b) { return (static_cast<std::int64_t>(std::min(a, b)) << 30) | std::max(a, b); }

struct KeyHash {
  std::size_t operator()(const Key& k) const {
    std::uint64_t h = 1469598103934665603ull;
    for (std::int64_t a : k) {
      if (a == kNone) break;
      h ^= static_cast<std::uint64_t>(a);
      h *= 1099511628211ull;
    }
    return h;
  }
};

struct Polygon {
  PlaneTag tag;
  std::vector<int> vertex;  // indices into CellPolygons::key / position
};

struct CellPolygons {
  std::vector<Key> key;
  std::vector<Vec3> position;
  std::vector<Polygon> polygon;
  int merged_faces = 0;
  double merge_volume = 0;  // the cell's mesh volume minus its restricted cell's
};

// What of the VOI a vertex lies on, and whether that entity disappears from
// the mesh: inner VOI faces, edges and points, and the edges and points
// inside a planar boundary facet (coplanar pieces of a cell are one face).
struct VoiTopology {
  const Domain* domain = nullptr;
  const BoundaryFacets* facets = nullptr;

  // The atom of the VOI entity where the given VOI faces meet, and whether it is interior.
  std::pair<std::int64_t, bool> entity(const std::vector<std::int64_t>& faces) const {
    if (faces.size() == 1)
      return {atom(kFace, faces[0]), !domain->face_on_boundary(static_cast<int>(faces[0]))};
    std::vector<int> common(domain->faces()[faces[0]].begin(), domain->faces()[faces[0]].end());
    for (std::size_t k = 1; k < faces.size() && k < 3; ++k) {
      const auto& f = domain->faces()[faces[k]];
      common.erase(std::remove_if(common.begin(), common.end(),
                                  [&](int v) { return std::find(f.begin(), f.end(), v) == f.end(); }),
                   common.end());
    }
    if (common.size() >= 2)
      return {atom(kEdge, edge_id(common[0], common[1])), !facets->is_crease(common[0], common[1])};
    const int v = common.empty() ? -1 : common[0];
    return {atom(kPoint, v), v < 0 || !facets->is_crease_point(v)};
  }
  // Faces of a cell are grouped by plane: boundary pieces by their facet.
  std::int64_t plane_key(PlaneTag tag) const {
    if (tag.kind() != PlaneKind::TetFace) return tag.packed;
    return PlaneTag::tet_face(facets->facet_of_face(static_cast<int>(tag.id()))).packed;
  }
};

// Cancels directed edges used both ways (seams), chains the rest into loops
// and appends them as polygons, without the vertices flagged interior.
// Returns the number of loops.
int chain_loops(const std::vector<std::pair<int, int>>& e, PlaneTag tag, const std::vector<char>& interior,
                std::vector<Polygon>& out) {
  std::vector<std::pair<int, int>> rim;
  for (const auto& [a, b] : e)
    if (std::find(e.begin(), e.end(), std::make_pair(b, a)) == e.end()) rim.emplace_back(a, b);
  std::vector<char> used(rim.size(), 0);
  int loops = 0;
  for (std::size_t s = 0; s < rim.size(); ++s) {
    if (used[s]) continue;
    Polygon poly;
    poly.tag = tag;
    std::size_t cur = s;
    while (!used[cur]) {
      used[cur] = 1;
      if (!interior[rim[cur].first]) poly.vertex.push_back(rim[cur].first);
      const int head = rim[cur].second;
      std::size_t nxt = cur;
      for (std::size_t t = 0; t < rim.size(); ++t)
        if (!used[t] && rim[t].first == head) {
          nxt = t;
          break;
        }
      if (nxt == cur) break;
      cur = nxt;
    }
    if (poly.vertex.size() >= 3) out.push_back(std::move(poly)), ++loops;
  }
  return loops;
}

// Divergence flux int x.n dA / 3 (relative to o) of a loop fanned from the
// mean of its points, as cell_geometry fans faces.
double fan_flux(const std::vector<int>& loop, const std::vector<Vec3>& position, const Vec3& o) {
  Vec3 m = Vec3::Zero();
  for (int v : loop) m += position[v];
  m /= static_cast<double>(loop.size());
  double flux = 0;
  for (std::size_t k = 0; k < loop.size(); ++k)
    flux += (m - o).dot((position[loop[k]] - o).cross(position[loop[(k + 1) % loop.size()]] - o)) / 6.0;
  return flux;
}

// Whether a loop, seen along its area vector, is a simple polygon: no two
// edges that are not neighbours cross or touch.
bool simple_loop(const std::vector<int>& loop, const std::vector<Vec3>& position, const Vec3& area) {
  const Vec3 n = area.normalized();
  const Vec3 u = n.unitOrthogonal(), w = n.cross(u);
  const int m = static_cast<int>(loop.size());
  std::vector<Eigen::Vector2d> q(m);
  for (int k = 0; k < m; ++k) q[k] = {u.dot(position[loop[k]]), w.dot(position[loop[k]])};
  auto orient = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
    const Eigen::Vector2d x = b - a, y = c - a;
    return x.x() * y.y() - x.y() * y.x();
  };
  for (int i = 0; i < m; ++i)
    for (int j = i + 2; j < m; ++j) {
      if (i == 0 && j == m - 1) continue;
      const auto &a = q[i], &b = q[(i + 1) % m], &c = q[j], &d = q[(j + 1) % m];
      const double abc = orient(a, b, c), abd = orient(a, b, d), cda = orient(c, d, a), cdb = orient(c, d, b);
      if (abc == 0 && abd == 0) {  // collinear: do they overlap along the line?
        const Eigen::Vector2d t = b - a;
        const double s0 = t.dot(c - a), s1 = t.dot(d - a);
        if (std::max(s0, s1) >= 0 && std::min(s0, s1) <= t.squaredNorm()) return false;
      } else if (abc * abd <= 0 && cda * cdb <= 0) {
        return false;
      }
    }
  return true;
}

// The centroid of a cell from its planar polygons: tetrahedra from its first
// point to the fan of each polygon from its first point.
Vec3 cell_centroid(const CellPolygons& cell) {
  const Vec3 o = cell.position[0];
  Vec3 first = Vec3::Zero();
  double volume = 0;
  for (const Polygon& poly : cell.polygon) {
    const Vec3& a = cell.position[poly.vertex[0]];
    for (std::size_t k = 1; k + 1 < poly.vertex.size(); ++k) {
      const Vec3 &b = cell.position[poly.vertex[k]], &c = cell.position[poly.vertex[k + 1]];
      const double v = (a - o).dot((b - o).cross(c - o)) / 6.0;
      volume += v;
      first += v * (a + b + c - 3 * o) / 4.0;
    }
  }
  return o + first / volume;
}

// A boundary polygon of one cell, the facets it covers and its skewness.
struct BoundaryGroup {
  int polygon;
  std::vector<int> facets;
  double skewness;
};

// Repeatedly merges the most skewed boundary polygon above merge.max_skewness
// (or with an inverted pyramid) with the neighbouring boundary polygon
// (sharing an edge, on facets of the same label that meet at a bend of at most
// the feature angle) that gives the least skewed simple loop, while that
// lowers its skewness. Returns the merged faces' volume minus the pieces'.
double merge_skewed_boundary_faces(CellPolygons& cell, const std::vector<char>& interior,
                                   const BoundaryFacets& facets, const BoundaryMerge& merge, int& merged) {
  const double cos_bend = std::cos(merge.feature_angle * M_PI / 180);
  const Vec3 centre = cell_centroid(cell);
  const Vec3 o = cell.position[0];
  // Infinite where the face's pyramid from the centre is inverted (a cell
  // wrapped around a concave part of the surface): checkMesh fails that too.
  auto skewness = [&](const std::vector<int>& loop) {
    const int n = static_cast<int>(loop.size());
    const Vec3 fc = loop_centroid(cell.position, loop.data(), n), area = loop_area(cell.position, loop.data(), n);
    if ((fc - centre).dot(area) <= 0) return HUGE_VAL;
    return face_skewness(cell.position, loop.data(), n, fc, area, centre, nullptr);
  };
  std::vector<BoundaryGroup> groups;
  for (std::size_t p = 0; p < cell.polygon.size(); ++p)
    if (cell.polygon[p].tag.kind() == PlaneKind::TetFace)
      groups.push_back({static_cast<int>(p), {static_cast<int>(cell.polygon[p].tag.id())},
                        skewness(cell.polygon[p].vertex)});
  auto directed_edges = [&](int p, std::vector<std::pair<int, int>>& e) {
    const auto& l = cell.polygon[p].vertex;
    for (std::size_t k = 0; k < l.size(); ++k) e.emplace_back(l[k], l[(k + 1) % l.size()]);
  };
  auto compatible = [&](const BoundaryGroup& a, const BoundaryGroup& b) {
    if (facets.label(a.facets[0]) != facets.label(b.facets[0])) return false;
    for (int i : a.facets)
      for (int j : b.facets)
        if (facets.normal(i).dot(facets.normal(j)) >= cos_bend) return true;
    return false;
  };
  double volume_change = 0;
  std::vector<char> settled(groups.size(), 0);  // no merge lowers its skewness (until the next merge)
  for (;;) {
    int g = -1;
    for (std::size_t h = 0; h < groups.size(); ++h)
      if (!settled[h] && groups[h].skewness > merge.max_skewness && (g < 0 || groups[h].skewness > groups[g].skewness))
        g = static_cast<int>(h);
    if (g < 0) break;
    std::vector<std::pair<int, int>> eg;
    directed_edges(groups[g].polygon, eg);
    int best = -1;
    Polygon best_loop;
    double best_skew = groups[g].skewness;
    for (std::size_t h = 0; h < groups.size(); ++h) {
      if (static_cast<int>(h) == g || !compatible(groups[g], groups[h])) continue;
      std::vector<std::pair<int, int>> e = eg;
      directed_edges(groups[h].polygon, e);
      const bool touching = std::any_of(e.begin() + eg.size(), e.end(), [&](const std::pair<int, int>& x) {
        return std::find(eg.begin(), eg.end(), std::make_pair(x.second, x.first)) != eg.end();
      });
      std::vector<Polygon> joined;
      if (!touching || chain_loops(e, cell.polygon[groups[h].polygon].tag, interior, joined) != 1) continue;
      const auto& loop = joined[0].vertex;
      if (!simple_loop(loop, cell.position, loop_area(cell.position, loop.data(), static_cast<int>(loop.size()))))
        continue;
      const double skew = skewness(joined[0].vertex);
      if (skew < best_skew) best = static_cast<int>(h), best_skew = skew, best_loop = std::move(joined[0]);
    }
    if (best < 0) {
      settled[g] = 1;
      continue;
    }
    Polygon& kept = cell.polygon[groups[best].polygon];
    volume_change += fan_flux(best_loop.vertex, cell.position, o) -
                     fan_flux(cell.polygon[groups[g].polygon].vertex, cell.position, o) -
                     fan_flux(kept.vertex, cell.position, o);
    kept = std::move(best_loop);
    cell.polygon[groups[g].polygon].vertex.clear();
    groups[best].skewness = best_skew;
    groups[best].facets.insert(groups[best].facets.end(), groups[g].facets.begin(), groups[g].facets.end());
    groups.erase(groups.begin() + g);
    settled.assign(groups.size(), 0);  // the merged face is a new neighbour for others
    ++merged;
  }
  cell.polygon.erase(std::remove_if(cell.polygon.begin(), cell.polygon.end(),
                                    [](const Polygon& p) { return p.vertex.empty(); }),
                     cell.polygon.end());
  return volume_change;
}

// Where more than four cells meet (seeds on a lattice, or cospherical), each
// cell's vertex lies on only some of the bisectors through it, and not every
// seed of that point is a Delaunay neighbour of every other. The vertex is
// named by all the seeds as near to it as `named[0]` (to rounding; in a power
// diagram, at the same power distance), found from `named` outwards through
// the diagram's neighbours (the seeds of one empty sphere are connected in
// the triangulation), so that every cell around the point gives it the same name.
void add_equidistant_seeds(const Vec3& x, const std::vector<Vec3>& seeds, const RestrictedDiagram& rvd,
                           std::vector<int>& named) {
  const Neighbours& neighbours = rvd.neighbours();
  const double r2 = (x - seeds[named[0]]).squaredNorm(), r = std::sqrt(r2);
  const double tolerance = 1e-9 * r + 1e-13 * x.cwiseAbs().maxCoeff();
  const double band = 2 * r * tolerance;  // on squared distances
  auto equidistant = [&](int j) {
    if (!rvd.power_sites()) return std::abs((x - seeds[j]).squaredNorm() - r2) <= band;
    const Plane between = rvd.plane(named[0], j);
    return std::abs(between.eval(x)) <= tolerance * between.n.norm();  // x within tolerance of the plane
  };
  for (std::size_t k = 0; k < named.size(); ++k)
    for (const int* j = neighbours.begin(named[k]); j != neighbours.end(named[k]); ++j)
      if (equidistant(*j) && std::find(named.begin(), named.end(), *j) == named.end()) named.push_back(*j);
}

// The polygons of one seed's cell, pieces joined and vertices named.
CellPolygons cell_polygons(int seed, const std::vector<ConvexCell>& pieces, const VoiTopology& voi,
                           const RestrictedDiagram& rvd, const std::vector<Vec3>& seeds,
                           const BoundaryMerge& merge) {
  CellPolygons out;
  std::unordered_map<Key, int, KeyHash> local;
  std::vector<char> interior;  // by local vertex
  std::map<std::int64_t, std::vector<std::pair<int, int>>> edges;  // by plane tag: directed edges
  for (const ConvexCell& piece : pieces) {
    // Tags of the faces through each vertex.
    std::vector<std::vector<PlaneTag>> through(piece.vertex_count());
    for (int f = 0; f < piece.face_count(); ++f)
      for (int k = 0; k < piece.face_size(f); ++k) through[piece.face_begin(f)[k]].push_back(piece.face_tag(f));
    std::vector<int> id(piece.vertex_count(), -1);
    for (int v = 0; v < piece.vertex_count(); ++v) {
      if (through[v].empty()) continue;
      std::vector<std::int64_t> atoms, voi_faces;
      std::vector<int> named = {seed};
      for (PlaneTag t : through[v]) {
        if (t.kind() == PlaneKind::Bisector) named.push_back(static_cast<int>(t.id()));
        else if (t.kind() == PlaneKind::Wall) atoms.push_back(atom(kWall, t.id()));
        else voi_faces.push_back(t.id());
      }
      add_equidistant_seeds(piece.vertex(v), seeds, rvd, named);
      for (int j : named) atoms.push_back(atom(kSeed, j));
      bool inner = false;
      if (!voi_faces.empty()) {
        const auto [a, in] = voi.entity(voi_faces);
        atoms.push_back(a);
        inner = in;
      }
      std::sort(atoms.begin(), atoms.end());
      atoms.erase(std::unique(atoms.begin(), atoms.end()), atoms.end());
      Key key;
      key.fill(kNone);
      for (std::size_t k = 0; k < atoms.size() && k < kMaxAtoms; ++k) key[k] = atoms[k];
      const auto [it, fresh] = local.emplace(key, static_cast<int>(out.key.size()));
      if (fresh) {
        out.key.push_back(key);
        out.position.push_back(piece.vertex(v));
        // On an inner VOI face, a vertex with three seeds in its name is where
        // an edge of the cell crosses that face: a point of an edge, dropped
        // from the loops. With four or more it is a corner of the cell (a
        // Voronoi vertex on the face, or crossings merged by one name) and stays.
        interior.push_back(inner && named.size() <= 3);
      }
      id[v] = it->second;
    }
    for (int f = 0; f < piece.face_count(); ++f) {
      const PlaneTag tag = piece.face_tag(f);
      if (tag.kind() == PlaneKind::TetFace && !voi.domain->face_on_boundary(static_cast<int>(tag.id()))) continue;
      auto& e = edges[voi.plane_key(tag)];
      const int* loop = piece.face_begin(f);
      const int n = piece.face_size(f);
      for (int k = 0; k < n; ++k) {
        const int a = id[loop[k]], b = id[loop[(k + 1) % n]];
        if (a != b) e.emplace_back(a, b);
      }
    }
  }
  // Per plane: cancel edges used both ways (piece seams), chain the rest into
  // loops, drop vertices that only inner VOI faces made.
  for (const auto& [packed, e] : edges) chain_loops(e, PlaneTag{packed}, interior, out.polygon);
  if (merge.max_skewness > 0 && voi.facets && !out.polygon.empty())
    out.merge_volume = merge_skewed_boundary_faces(out, interior, *voi.facets, merge, out.merged_faces);
  return out;
}

// Removes the faces not kept, and the points only they used.
void remove_faces(PolyMesh& mesh, const std::vector<char>& keep) {
  PolyMesh out;
  std::vector<int> point_id(mesh.points.size(), -1);
  for (int f = 0; f < mesh.face_count(); ++f) {
    if (!keep[f]) continue;
    for (int k = 0; k < mesh.face_size(f); ++k) {
      int& id = point_id[mesh.face_begin(f)[k]];
      if (id < 0) id = static_cast<int>(out.points.size()), out.points.push_back(mesh.points[mesh.face_begin(f)[k]]);
      out.face_points.push_back(id);
    }
    out.face_offset.push_back(static_cast<int>(out.face_points.size()));
    out.owner.push_back(mesh.owner[f]);
    out.neighbour.push_back(mesh.neighbour[f]);
    out.face_plane.push_back(mesh.face_plane[f]);
    out.face_label.push_back(mesh.face_label[f]);
  }
  mesh.points = std::move(out.points);
  mesh.face_points = std::move(out.face_points);
  mesh.face_offset = std::move(out.face_offset);
  mesh.owner = std::move(out.owner);
  mesh.neighbour = std::move(out.neighbour);
  mesh.face_plane = std::move(out.face_plane);
  mesh.face_label = std::move(out.face_label);
}

}  // namespace

void BoundaryMerge::validate() const {
  if (!(max_skewness >= 0) || std::isinf(max_skewness))
    throw InputError("the boundary skewness limit must be >= 0 (got " + std::to_string(max_skewness) + ")");
  if (!(feature_angle >= 0 && feature_angle < 90))
    throw InputError("the feature angle must be in [0, 90) degrees (got " + std::to_string(feature_angle) + ")");
}

PolyMesh build_mesh(const Region& region, const std::vector<Vec3>& seeds, const BoundaryMerge& merge,
                    std::optional<PowerSites> power) {
  merge.validate();
  const RestrictedDiagram rvd(region, seeds, std::move(power));
  std::optional<BoundaryFacets> facets;
  if (region.domain) facets.emplace(*region.domain);
  const VoiTopology voi{region.domain, facets ? &*facets : nullptr};
  const int n = rvd.size();
  PolyMesh mesh;
  if (region.domain) mesh.label_name = region.domain->label_names();
  // Cells are built in parallel a block at a time, so that only one block's
  // polygons are held, and welded in seed order (deterministic). Each interior
  // face is emitted by its lower seed, the neighbour recorded as a seed id
  // until every cell is numbered.
  constexpr int kBlock = 1 << 14;
  std::vector<int> cell_of(n, -1);
  std::unordered_map<Key, int, KeyHash> point_of;
  std::vector<CellPolygons> cells;
  for (int first = 0; first < n; first += kBlock) {
    const int count = std::min(kBlock, n - first);
    cells.assign(count, CellPolygons{});
    parallel_for(count, [&](std::size_t k) {
      thread_local std::vector<ConvexCell> pieces;
      const int i = first + static_cast<int>(k);
      rvd.cell(i, pieces);
      cells[k] = cell_polygons(i, pieces, voi, rvd, seeds, merge);
    });
    // PolyMesh indexes with int; a block adds far fewer than 2^26 face points.
    constexpr std::size_t kRoom = std::numeric_limits<int>::max() - (std::size_t{1} << 26);
    if (mesh.face_points.size() > kRoom || mesh.points.size() > kRoom)
      throw InputError("the mesh of " + std::to_string(n) + " cells outgrows PolyMesh's 32-bit indices (" +
                       std::to_string(mesh.face_points.size()) + " face points after " + std::to_string(first) +
                       " cells)");
    for (int k = 0; k < count; ++k) {
      const int i = first + k;
      const CellPolygons& cp = cells[k];
      if (cp.polygon.empty()) continue;
      const int c = cell_of[i] = mesh.cell_count();
      mesh.merged_boundary_faces += cp.merged_faces;
      mesh.merge_volume += cp.merge_volume;
      mesh.cell_seed.push_back(i);
      int reg = 0;
      if (region.domain) {
        const int t = region.domain->locate(seeds[i]);
        if (t >= 0) reg = region.domain->tet_region()[t];
      }
      mesh.cell_region.push_back(reg);
      for (const Polygon& poly : cp.polygon) {
        int nb = -1, plane = -1, label = -1;
        if (poly.tag.kind() == PlaneKind::Bisector) {
          nb = static_cast<int>(poly.tag.id());
          if (nb < i) continue;  // emitted by the neighbour (or the neighbour vanished)
        } else {
          plane = static_cast<int>(poly.tag.id());
          label = !region.domain ? 0
                  : poly.tag.kind() == PlaneKind::Wall ? region.domain->wall_label(plane)
                                                       : facets->label(plane);
        }
        // Vertices that got one name (where more than four cells meet) appear
        // once; a face left with fewer than three is a point or an edge.
        const std::size_t start = mesh.face_points.size();
        for (int v : poly.vertex) {
          const auto [it, fresh] = point_of.emplace(cp.key[v], static_cast<int>(mesh.points.size()));
          if (fresh) mesh.points.push_back(cp.position[v]);
          if (mesh.face_points.size() == start || mesh.face_points.back() != it->second)
            mesh.face_points.push_back(it->second);
        }
        if (mesh.face_points.size() > start + 1 && mesh.face_points.back() == mesh.face_points[start])
          mesh.face_points.pop_back();
        if (mesh.face_points.size() < start + 3) {
          mesh.face_points.resize(start);
          continue;
        }
        mesh.face_offset.push_back(static_cast<int>(mesh.face_points.size()));
        mesh.owner.push_back(c);
        mesh.neighbour.push_back(nb);
        mesh.face_plane.push_back(plane);
        mesh.face_label.push_back(label);
      }
    }
  }
  std::vector<char> keep(mesh.face_count(), 1);
  bool dropped = false;
  for (int f = 0; f < mesh.face_count(); ++f) {
    int& nb = mesh.neighbour[f];
    if (nb < 0) continue;
    nb = cell_of[nb];
    if (nb < 0) keep[f] = 0, dropped = true;  // the neighbour's cell vanished (rounding): it never emits this face
  }
  if (dropped) remove_faces(mesh, keep);
  return mesh;
}

}  // namespace cvtmesh
