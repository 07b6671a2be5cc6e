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
  std::vector<std::string> problems;  ///< first few, human-readable
};

/// expected_volume: the VOI's volume (negative to skip that comparison).
MeshCheck check_mesh(const PolyMesh& mesh, double expected_volume, double rel_tol = 1e-9);

}  // namespace cvtmesh
