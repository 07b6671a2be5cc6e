// A closed polygonal surface, as users' surface files give it.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "cvtmesh/engine/geometry.hpp"

namespace cvtmesh {

/// Points and polygonal facets (each a loop of point indices), with an
/// optional surface label per facet and label names.
struct Surface {
  std::vector<Vec3> point;
  std::vector<std::vector<int>> facet;
  std::vector<int> label;  ///< empty, or one per facet
  std::map<int, std::string> label_name;
};

}  // namespace cvtmesh
