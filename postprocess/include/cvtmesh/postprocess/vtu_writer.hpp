// VTK XML unstructured grid of VTK_POLYHEDRON cells (faces / faceoffsets),
// with per-cell data arrays; written to a temporary file, then renamed.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "cvtmesh/postprocess/polymesh.hpp"

namespace cvtmesh {

struct CellArray {
  std::string name;
  std::vector<double> value;  ///< #cells
};

void write_vtu(const std::string& path, const PolyMesh& mesh, const std::vector<CellArray>& cell_data);

}  // namespace cvtmesh
