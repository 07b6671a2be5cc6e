// The final conforming polyhedral mesh: points shared by all cells that meet
// there, each face stored once with its owner and neighbour cells.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "cvtmesh/engine/geometry.hpp"

namespace cvtmesh {

struct PolyMesh {
  std::vector<Vec3> points;
  /// Face f's point loop is face_points[face_offset[f], face_offset[f+1]),
  /// counter-clockwise seen from outside its owner (normal owner -> neighbour).
  std::vector<int> face_offset = {0};
  std::vector<int> face_points;
  std::vector<int> owner;      ///< #faces, cell index
  std::vector<int> neighbour;  ///< #faces, cell index or -1 on the boundary
  /// #faces: for boundary faces, the VOI plane they lie on (a wall of a convex
  /// VOI or box, or a planar facet of a general VOI); -1 for internal faces.
  std::vector<int> face_plane;
  /// #faces: for boundary faces, the VOI's surface label (0 when unlabelled); -1 inside.
  std::vector<int> face_label;
  std::vector<int> cell_seed;  ///< #cells: the seed each cell belongs to
  std::vector<int> cell_region;  ///< #cells: the VOI region id (0 without one)
  std::map<int, std::string> label_name;  ///< names of surface labels, where the VOI has them
  /// Boundary faces merged across bends of the surface (see BoundaryMerge),
  /// and the cells' volume minus the VOI's that this causes (0 without merges).
  int merged_boundary_faces = 0;
  double merge_volume = 0;
  /// Region by region: faces between two cells merged across a bend of an
  /// interface (see BoundaryMerge; the total volume is unchanged).
  int merged_interface_faces = 0;
  /// The cells' volume minus the VOI's: non-zero only where boundary faces
  /// were merged across bends of the surface (a feature angle above 0).
  double smoothing_volume = 0;

  int cell_count() const { return static_cast<int>(cell_seed.size()); }
  int face_count() const { return static_cast<int>(owner.size()); }
  int face_size(int f) const { return face_offset[f + 1] - face_offset[f]; }
  const int* face_begin(int f) const { return face_points.data() + face_offset[f]; }
  /// The faces of each cell (built on demand): #cells lists of face ids.
  std::vector<std::vector<int>> cell_faces() const;
};

}  // namespace cvtmesh
