#include "cvtmesh/postprocess/build_mesh.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <map>
#include <unordered_map>

#include "cvtmesh/engine/parallel.hpp"
#include "cvtmesh/engine/rvd.hpp"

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
};

// What of the VOI a vertex lies on, and whether that entity disappears from
// the mesh: inner VOI faces, edges and points, and the edges and points
// inside a planar boundary facet (coplanar pieces of a cell are one face).
struct VoiTopology {
  const Domain* domain = nullptr;

  explicit VoiTopology(const Domain* d) : domain(d) {}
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
      return {atom(kEdge, edge_id(common[0], common[1])), !domain->is_crease(common[0], common[1])};
    const int v = common.empty() ? -1 : common[0];
    return {atom(kPoint, v), v < 0 || !domain->is_crease_point(v)};
  }
  // Faces of a cell are grouped by plane: boundary pieces by their facet.
  std::int64_t plane_key(PlaneTag tag) const {
    if (tag.kind() != PlaneKind::TetFace) return tag.packed;
    return PlaneTag::tet_face(domain->face_facet(static_cast<int>(tag.id()))).packed;
  }
};

// The polygons of one seed's cell, pieces joined and vertices named.
CellPolygons cell_polygons(int seed, const std::vector<ConvexCell>& pieces, const VoiTopology& voi) {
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
      std::vector<std::int64_t> atoms = {atom(kSeed, seed)}, voi_faces;
      for (PlaneTag t : through[v]) {
        if (t.kind() == PlaneKind::Bisector) atoms.push_back(atom(kSeed, t.id()));
        else if (t.kind() == PlaneKind::Wall) atoms.push_back(atom(kWall, t.id()));
        else voi_faces.push_back(t.id());
      }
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
        interior.push_back(inner);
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
  for (auto& [packed, e] : edges) {
    std::vector<std::pair<int, int>> rim;
    for (const auto& [a, b] : e)
      if (std::find(e.begin(), e.end(), std::make_pair(b, a)) == e.end()) rim.emplace_back(a, b);
    std::vector<char> used(rim.size(), 0);
    for (std::size_t s = 0; s < rim.size(); ++s) {
      if (used[s]) continue;
      Polygon poly;
      poly.tag = PlaneTag{packed};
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
      if (poly.vertex.size() >= 3) out.polygon.push_back(std::move(poly));
    }
  }
  return out;
}

}  // namespace

PolyMesh build_mesh(const Region& region, const std::vector<Vec3>& seeds) {
  const RestrictedDiagram rvd(region, seeds);
  const VoiTopology voi(region.domain);
  const int n = rvd.size();
  std::vector<CellPolygons> cells(n);
  parallel_for(n, [&](std::size_t i) {
    thread_local std::vector<ConvexCell> pieces;
    rvd.cell(static_cast<int>(i), pieces);
    cells[i] = cell_polygons(static_cast<int>(i), pieces, voi);
  });

  PolyMesh mesh;
  if (region.domain) mesh.label_name = region.domain->label_names();
  std::vector<int> cell_of(n, -1);
  for (int i = 0; i < n; ++i)
    if (!cells[i].polygon.empty()) {
      cell_of[i] = mesh.cell_count();
      mesh.cell_seed.push_back(i);
      int reg = 0;
      if (region.domain) {
        const int t = region.domain->locate(seeds[i]);
        if (t >= 0) reg = region.domain->tet_region()[t];
      }
      mesh.cell_region.push_back(reg);
    }
  // Weld in seed order (deterministic); each interior face is emitted by its
  // lower cell, so both cells reference the same face.
  std::unordered_map<Key, int, KeyHash> point_of;
  for (int i = 0; i < n; ++i) {
    const int c = cell_of[i];
    if (c < 0) continue;
    const CellPolygons& cp = cells[i];
    for (const Polygon& poly : cp.polygon) {
      int nb = -1, plane = -1, label = -1;
      if (poly.tag.kind() == PlaneKind::Bisector) {
        nb = cell_of[poly.tag.id()];
        if (nb < c) continue;  // emitted by the neighbour, or the neighbour vanished
      } else {
        plane = static_cast<int>(poly.tag.id());
        label = !region.domain ? 0
                : poly.tag.kind() == PlaneKind::Wall ? region.domain->wall_label(plane)
                                                     : region.domain->facet_label(plane);
      }
      for (int v : poly.vertex) {
        const auto [it, fresh] = point_of.emplace(cp.key[v], static_cast<int>(mesh.points.size()));
        if (fresh) mesh.points.push_back(cp.position[v]);
        mesh.face_points.push_back(it->second);
      }
      mesh.face_offset.push_back(static_cast<int>(mesh.face_points.size()));
      mesh.owner.push_back(c);
      mesh.neighbour.push_back(nb);
      mesh.face_plane.push_back(plane);
      mesh.face_label.push_back(label);
    }
  }
  return mesh;
}

}  // namespace cvtmesh
