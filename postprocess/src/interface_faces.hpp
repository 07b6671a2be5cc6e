// Conforming interfaces between regions meshed one by one (Test 3): on each
// triangle between two regions, the faces of the cells on either side are
// refined into their common pieces, each one face between one cell of each
// side, and the points those pieces add are inserted into the other faces
// that run along them.
#pragma once
#include <vector>

#include "cvtmesh/postprocess/build_mesh.hpp"
#include "cvtmesh/postprocess/polymesh.hpp"
#include "vertex_name.hpp"

namespace cvtmesh {

/// A cell's face on an interface triangle, seen from its own side: a convex
/// loop, counter-clockwise seen from outside the cell.
struct InterfacePiece {
  int face = -1;  ///< the whole VOI's face (a triangle between two regions)
  int side = 0;   ///< the region of the cell
  int seed = -1;  ///< the cell's seed
  std::vector<Key> key;
  std::vector<Vec3> position;
};

/// One face of the common refinement: oriented as the lower region's piece.
struct InterfaceFace {
  int owner_seed = -1, neighbour_seed = -1;
  std::vector<Key> key;
  std::vector<Vec3> position;
};

/// Per interface triangle, each lower-region piece clipped by each piece of
/// the other side. A point where a bisector of each side crosses is named
/// by the triangle and the four seeds; other points keep the name of the
/// side's point they are, so that every cell around a point names it alike.
std::vector<InterfaceFace> refine_interfaces(std::vector<InterfacePiece> pieces);

/// The faces between the same two cells, joined where they share an edge:
/// always where they are coplanar (a flat interface: one planar face per pair
/// of cells, whatever the triangles under it); and, where two cells overlap
/// only in a sliver, so that their face is small and far to the side of the
/// line between their centroids (skewed, as checkMesh measures it), as
/// BoundaryMerge does on the boundary: each face more skewed than
/// merge.max_skewness is merged with the one (across a bend of at most
/// merge.feature_angle) that lowers its skewness most, while one does. Such a
/// face is slightly warped: its fan moves a little volume from one cell to
/// the other (the total is unchanged). centroid: by seed. Returns the number
/// of merges across bends.
int merge_interface_faces(std::vector<InterfaceFace>& faces, const std::vector<Vec3>& centroid,
                          const BoundaryMerge& merge);

/// Inserts, into each face of a cell with interface faces, the points of
/// those interface faces (its own cells' on either side) that lie inside one
/// of its edges: where the other side's cells end along the interface.
void insert_interface_points(PolyMesh& mesh, const std::vector<int>& interface_faces);

}  // namespace cvtmesh
