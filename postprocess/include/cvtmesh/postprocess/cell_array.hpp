// A named value per cell of a mesh: what the quality measures produce and the
// writers store beside the cells.
#pragma once
#include <string>
#include <vector>

namespace cvtmesh {

struct CellArray {
  std::string name;
  std::vector<double> value;  ///< #cells
};

}  // namespace cvtmesh
