// Cheap invariants of a PolyMesh: every run can verify its tiling.
#pragma once
#include <string>
#include <vector>

#include "cvtmesh/postprocess/polymesh.hpp"

namespace cvtmesh {

struct MeshCheck {
  bool valid = false;
  std::vector<double> cell_volume;  ///< #cells, by the divergence theorem
  double total_volume = 0;
  int open_cells = 0;          ///< cells whose faces do not close up
  int bad_faces = 0;           ///< faces with < 3 points or repeated points
  int inverted_cells = 0;      ///< cells of non-positive volume
  int unused_points = 0;       ///< points no face uses (checkMesh fails them)
  std::vector<std::string> problems;  ///< first few, human-readable
};

/// expected_volume: the VOI's volume (negative to skip that comparison).
MeshCheck check_mesh(const PolyMesh& mesh, double expected_volume, double rel_tol = 1e-9);

/// The finer checks of `cvtmesh check`, each relative to a cell's size V^(1/3).
/// Faces between cells of different regions (a VOI meshed region by region)
/// follow a faceted interface as boundary faces follow the faceted boundary,
/// and are measured with the boundary faces.
struct ShapeCheck {
  /// A point beyond the plane of one of its cell's internal faces. (A
  /// restricted Voronoi cell lies inside every bisector: it is convex across
  /// its internal faces even where a concave VOI boundary cuts it.)
  int non_convex_cells = 0;
  int concave_boundary_cells = 0;  ///< a point beyond one of its boundary (or interface) faces: concave there
  int warped_faces = 0;       ///< an internal face with a point off its plane
  /// Boundary faces with a point off their plane: expected only where faces
  /// were merged across bends of a curved surface (BoundaryMerge).
  int warped_boundary_faces = 0;
  int open_boundary_edges = 0;  ///< boundary edges not met once each way by boundary faces
  double max_concavity = 0, max_warp = 0, max_boundary_warp = 0;
  std::vector<std::string> problems;
};

ShapeCheck check_shapes(const PolyMesh& mesh, double rel_tol = 1e-8);

}  // namespace cvtmesh
