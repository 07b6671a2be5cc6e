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
#include "interface_faces.hpp"
#include "vertex_name.hpp"

namespace cvtmesh {

namespace {

struct Polygon {
  PlaneTag tag;
  std::vector<int> vertex;  // indices into CellPolygons::key / position
};

struct CellPolygons {
  std::vector<Key> key;
  std::vector<Vec3> position;
  std::vector<Polygon> polygon;
  std::vector<Polygon> interface;  // on interface triangles (tagged by the part's face)
  int merged_faces = 0;
  double merge_volume = 0;  // the cell's mesh volume minus its restricted cell's
};

// What of the VOI a vertex lies on, and whether that entity disappears from
// the mesh: inner VOI faces, edges and points, and the edges and points
// inside a planar boundary facet (coplanar pieces of a cell are one face).
// For one region of a VOI meshed region by region, atoms name the whole
// VOI's faces and points, so that both sides of an interface name alike.
struct VoiTopology {
  const Domain* domain = nullptr;
  const BoundaryFacets* facets = nullptr;
  const SubDomain* part = nullptr;

  int point(int v) const { return part ? part->point[v] : v; }
  bool interface(PlaneTag t) const {
    return part && t.kind() == PlaneKind::TetFace && part->interface[static_cast<int>(t.id())];
  }
  // The atom of the VOI entity where the given VOI faces meet, and whether it is interior.
  std::pair<std::int64_t, bool> entity(const std::vector<std::int64_t>& faces) const {
    if (faces.size() == 1)
      return {atom(kFace, part ? part->face[faces[0]] : faces[0]), !domain->face_on_boundary(static_cast<int>(faces[0]))};
    std::vector<int> common(domain->faces()[faces[0]].begin(), domain->faces()[faces[0]].end());
    for (std::size_t k = 1; k < faces.size() && k < 3; ++k) {
      const auto& f = domain->faces()[faces[k]];
      common.erase(std::remove_if(common.begin(), common.end(),
                                  [&](int v) { return std::find(f.begin(), f.end(), v) == f.end(); }),
                   common.end());
    }
    if (common.size() >= 2)
      return {atom(kEdge, edge_id(point(common[0]), point(common[1]))), !facets->is_crease(common[0], common[1])};
    const int v = common.empty() ? -1 : common[0];
    return {atom(kPoint, v < 0 ? v : point(v)), v < 0 || !facets->is_crease_point(v)};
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
  int loops = 0;
  for (const std::vector<int>& rim : rim_loops(e)) {
    Polygon poly;
    poly.tag = tag;
    for (int v : rim)
      if (!interior[v]) poly.vertex.push_back(v);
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

// The centroid of a cell from its planar polygons: tetrahedra from its first
// point to the fan of each polygon from its first point.
Vec3 cell_centroid(const CellPolygons& cell) {
  const Vec3 o = cell.position[0];
  Vec3 first = Vec3::Zero();
  double volume = 0;
  for (const auto* polygons : {&cell.polygon, &cell.interface}) {
    for (const Polygon& poly : *polygons) {
      const Vec3& a = cell.position[poly.vertex[0]];
      for (std::size_t k = 1; k + 1 < poly.vertex.size(); ++k) {
        const Vec3 &b = cell.position[poly.vertex[k]], &c = cell.position[poly.vertex[k + 1]];
        const double v = (a - o).dot((b - o).cross(c - o)) / 6.0;
        volume += v;
        first += v * (a + b + c - 3 * o) / 4.0;
      }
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

// The polygons of one seed's cell, pieces joined and vertices named (by the
// seeds' ids in `global`, when given).
CellPolygons cell_polygons(int seed, const std::vector<ConvexCell>& pieces, const VoiTopology& voi,
                           const RestrictedDiagram& rvd, const std::vector<Vec3>& seeds,
                           const std::vector<int>* global, const BoundaryMerge& merge) {
  CellPolygons out;
  std::unordered_map<Key, int, KeyHash> local;
  std::vector<char> interior;  // by local vertex
  std::map<std::int64_t, std::vector<std::pair<int, int>>> edges;  // by plane tag: directed edges
  std::map<std::int64_t, std::vector<std::pair<int, int>>> interface_edges;  // by the part's face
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
      for (int j : named) atoms.push_back(atom(kSeed, global ? (*global)[j] : j));
      bool inner = false;
      if (!voi_faces.empty()) {
        const auto [a, in] = voi.entity(voi_faces);
        // A point of the VOI is named by itself, whichever cells meet there
        // (the cells of both sides of an interface, say).
        if (atom_kind(a) == kPoint && atom_id(a) >= 0) atoms.clear();
        atoms.push_back(a);
        inner = in;
      }
      const Key key = make_key(std::move(atoms));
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
      auto& e = voi.interface(tag) ? interface_edges[tag.packed] : edges[voi.plane_key(tag)];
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
  for (const auto& [packed, e] : interface_edges) chain_loops(e, PlaneTag{packed}, interior, out.interface);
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

// Cells of one or more restricted diagrams welded into one PolyMesh by the
// names of their vertices. Cells are built in parallel a block at a time, so
// that only one block's polygons are held, and welded in seed order
// (deterministic). Each interior face is emitted by its lower seed, the
// neighbour recorded as a seed id until every cell is numbered.
class MeshAssembly {
 public:
  explicit MeshAssembly(int seeds) : cell_of_(seeds, -1), centroid_(seeds, Vec3::Zero()) {}

  /// The cells of `seeds` (ids `global`, or 0..n-1 when null) in `region`.
  void add(const Region& region, const SubDomain* part, const std::vector<Vec3>& seeds, const std::vector<int>* global,
           const BoundaryMerge& merge, std::optional<PowerSites> power) {
    const RestrictedDiagram rvd(region, seeds, std::move(power));
    std::optional<BoundaryFacets> facets;
    if (region.domain) facets.emplace(*region.domain);
    const VoiTopology voi{region.domain, facets ? &*facets : nullptr, part};
    const int n = rvd.size();
    if (region.domain && mesh_.label_name.empty()) mesh_.label_name = region.domain->label_names();
    constexpr int kBlock = 1 << 14;
    std::vector<CellPolygons> cells;
    for (int first = 0; first < n; first += kBlock) {
      const int count = std::min(kBlock, n - first);
      cells.assign(count, CellPolygons{});
      parallel_for(count, [&](std::size_t k) {
        thread_local std::vector<ConvexCell> pieces;
        const int i = first + static_cast<int>(k);
        rvd.cell(i, pieces);
        cells[k] = cell_polygons(i, pieces, voi, rvd, seeds, global, merge);
      });
      // PolyMesh indexes with int; a block adds far fewer than 2^26 face points.
      constexpr std::size_t kRoom = std::numeric_limits<int>::max() - (std::size_t{1} << 26);
      if (mesh_.face_points.size() > kRoom || mesh_.points.size() > kRoom)
        throw InputError("the mesh of " + std::to_string(cell_of_.size()) + " cells outgrows PolyMesh's 32-bit indices (" +
                         std::to_string(mesh_.face_points.size()) + " face points after " +
                         std::to_string(mesh_.cell_count()) + " cells)");
      for (int k = 0; k < count; ++k) weld(cells[k], first + k, region, part, seeds, global, voi);
    }
  }

  /// The common refinement of the interface pieces, and the points it adds
  /// inserted where other faces run along them.
  void join_interfaces(const BoundaryMerge& merge) {
    std::vector<int> interface_faces;
    std::vector<InterfaceFace> refined = refine_interfaces(std::move(pieces_));
    mesh_.merged_interface_faces = merge_interface_faces(refined, centroid_, merge);
    for (InterfaceFace& f : refined) {
      const int a = cell_of_[f.owner_seed], b = cell_of_[f.neighbour_seed];
      if (a < 0 || b < 0) continue;
      if (emit(f.key, f.position, a, -1, -1)) interface_faces.push_back(mesh_.face_count() - 1), mesh_.neighbour.back() = b;
    }
    pieces_.clear();
    if (!interface_faces.empty()) insert_interface_points(mesh_, interface_faces);
    // Points of the pieces that no face kept: a VOI point inside a flat
    // interface, where two cells' pieces were joined around it.
    compact_ = true;
  }

  /// The mesh, with the neighbours of faces renumbered from seeds to cells.
  PolyMesh finish(std::size_t first_unmapped) {
    std::vector<char> keep(mesh_.face_count(), 1);
    bool dropped = false;
    for (std::size_t f = 0; f < first_unmapped; ++f) {
      int& nb = mesh_.neighbour[f];
      if (nb < 0) continue;
      nb = cell_of_[nb];
      if (nb < 0) keep[f] = 0, dropped = true;  // the neighbour's cell vanished (rounding): it never emits this face
    }
    if (dropped || compact_) remove_faces(mesh_, keep);
    return std::move(mesh_);
  }
  std::size_t face_count() const { return mesh_.owner.size(); }

 private:
  // Appends a face of the given points (named), unless fewer than three are left.
  bool emit(const std::vector<Key>& key, const std::vector<Vec3>& position, int owner, int plane, int label,
            const std::vector<int>* order = nullptr) {
    // Vertices that got one name (where more than four cells meet) appear
    // once; a face left with fewer than three is a point or an edge.
    const std::size_t start = mesh_.face_points.size();
    const std::size_t n = order ? order->size() : key.size();
    for (std::size_t k = 0; k < n; ++k) {
      const int v = order ? (*order)[k] : static_cast<int>(k);
      const auto [it, fresh] = point_of_.emplace(key[v], static_cast<int>(mesh_.points.size()));
      if (fresh) mesh_.points.push_back(position[v]);
      if (mesh_.face_points.size() == start || mesh_.face_points.back() != it->second)
        mesh_.face_points.push_back(it->second);
    }
    if (mesh_.face_points.size() > start + 1 && mesh_.face_points.back() == mesh_.face_points[start])
      mesh_.face_points.pop_back();
    if (mesh_.face_points.size() < start + 3) {
      mesh_.face_points.resize(start);
      return false;
    }
    mesh_.face_offset.push_back(static_cast<int>(mesh_.face_points.size()));
    mesh_.owner.push_back(owner);
    mesh_.neighbour.push_back(-1);
    mesh_.face_plane.push_back(plane);
    mesh_.face_label.push_back(label);
    return true;
  }

  void weld(const CellPolygons& cp, int local, const Region& region, const SubDomain* part,
            const std::vector<Vec3>& seeds, const std::vector<int>* global, const VoiTopology& voi) {
    if (cp.polygon.empty()) return;
    const int i = global ? (*global)[local] : local;
    const int c = cell_of_[i] = mesh_.cell_count();
    mesh_.merged_boundary_faces += cp.merged_faces;
    mesh_.merge_volume += cp.merge_volume;
    mesh_.cell_seed.push_back(i);
    int reg = 0;
    if (part) {
      reg = part->region;
    } else if (region.domain) {
      const int t = region.domain->locate(seeds[local]);
      if (t >= 0) reg = region.domain->tet_region()[t];
    }
    mesh_.cell_region.push_back(reg);
    for (const Polygon& poly : cp.polygon) {
      int nb = -1, plane = -1, label = -1;
      if (poly.tag.kind() == PlaneKind::Bisector) {
        nb = static_cast<int>(poly.tag.id());
        if (global) nb = (*global)[nb];
        if (nb < i) continue;  // emitted by the neighbour (or the neighbour vanished)
      } else {
        plane = static_cast<int>(poly.tag.id());
        label = !region.domain ? 0
                : poly.tag.kind() == PlaneKind::Wall ? region.domain->wall_label(plane)
                                                     : voi.facets->label(plane);
      }
      if (emit(cp.key, cp.position, c, plane, label, &poly.vertex)) mesh_.neighbour.back() = nb;
    }
    // Interface pieces, their points welded now so that both sides' pieces
    // see one position for a shared point.
    if (!cp.interface.empty()) centroid_[i] = cell_centroid(cp);  // for merge_interface_faces
    for (const Polygon& poly : cp.interface) {
      InterfacePiece piece{part->face[static_cast<int>(poly.tag.id())], part->region, i, {}, {}};
      for (int v : poly.vertex) {
        const auto [it, fresh] = point_of_.emplace(cp.key[v], static_cast<int>(mesh_.points.size()));
        if (fresh) mesh_.points.push_back(cp.position[v]);
        piece.key.push_back(cp.key[v]);
        piece.position.push_back(mesh_.points[it->second]);
      }
      pieces_.push_back(std::move(piece));
    }
  }

  PolyMesh mesh_;
  std::vector<int> cell_of_;  // by seed
  std::vector<Vec3> centroid_;  // by seed, of the cells with interface pieces
  std::unordered_map<Key, int, KeyHash> point_of_;
  std::vector<InterfacePiece> pieces_;
  bool compact_ = false;  // drop the points no face uses
};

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
  MeshAssembly assembly(static_cast<int>(seeds.size()));
  assembly.add(region, nullptr, seeds, nullptr, merge, std::move(power));
  return assembly.finish(assembly.face_count());
}

PolyMesh build_mesh_by_region(const std::vector<SubDomain>& parts, const std::vector<Vec3>& seeds,
                              const std::vector<int>& seed_part, const BoundaryMerge& merge) {
  merge.validate();
  MeshAssembly assembly(static_cast<int>(seeds.size()));
  for (std::size_t r = 0; r < parts.size(); ++r) {
    std::vector<int> global;
    std::vector<Vec3> local;
    for (std::size_t i = 0; i < seeds.size(); ++i)
      if (seed_part[i] == static_cast<int>(r)) global.push_back(static_cast<int>(i)), local.push_back(seeds[i]);
    assembly.add(Region::voi(parts[r].domain), &parts[r], local, &global, merge, std::nullopt);
  }
  const std::size_t welded = assembly.face_count();
  assembly.join_interfaces(merge);
  return assembly.finish(welded);
}

}  // namespace cvtmesh
