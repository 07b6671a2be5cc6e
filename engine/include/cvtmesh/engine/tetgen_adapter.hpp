// The only door to TetGen (AGPL-3): tetrahedralises a closed polygonal surface.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "cvtmesh/engine/domain.hpp"

namespace cvtmesh {

/// A closed surface: points and polygonal facets (each a loop of point
/// indices), with an optional surface label per facet and label names.
struct Surface {
  std::vector<Vec3> point;
  std::vector<std::vector<int>> facet;
  std::vector<int> label;  ///< empty, or one per facet
  std::map<int, std::string> label_name;
};

/// Runs TetGen with `switches` (e.g. "pq1.414a0.001") plus "Q" (quiet) on
/// the surface and returns the validated Domain named `name`; facet labels
/// become the Domain's surface labels.
Domain tetrahedralize(const Surface& surface, const std::string& switches, const std::string& name);

}  // namespace cvtmesh
