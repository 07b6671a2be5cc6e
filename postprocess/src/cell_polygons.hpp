// One cell's polygons for the mesh: the pieces of its restricted cell joined
// (faces on inner VOI faces vanish, coplanar pieces are one face), vertices
// named by the planes they lie on (vertex_name.hpp), and skewed boundary
// faces merged across bends (skewed_faces.hpp).
#pragma once
#include <cstdint>
#include <utility>
#include <vector>

#include "cvtmesh/engine/rvd.hpp"
#include "cvtmesh/engine/subdomain.hpp"
#include "cvtmesh/postprocess/boundary_facets.hpp"
#include "cvtmesh/postprocess/build_mesh.hpp"
#include "vertex_name.hpp"

namespace cvtmesh {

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
                std::vector<Polygon>& out);

// The centroid of a cell from its planar polygons: tetrahedra from its first
// point to the fan of each polygon from its first point.
Vec3 cell_centroid(const CellPolygons& cell);

// The polygons of one seed's cell, pieces joined and vertices named (by the
// seeds' ids in `global`, when given).
CellPolygons cell_polygons(int seed, const std::vector<ConvexCell>& pieces, const VoiTopology& voi,
                           const RestrictedDiagram& rvd, const std::vector<Vec3>& seeds,
                           const std::vector<int>* global, const BoundaryMerge& merge);

}  // namespace cvtmesh
