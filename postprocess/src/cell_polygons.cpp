#include "cell_polygons.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_map>

#include "cvtmesh/postprocess/cell_geometry.hpp"
#include "skewed_faces.hpp"

namespace cvtmesh {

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

namespace {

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

}  // namespace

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

}  // namespace cvtmesh
