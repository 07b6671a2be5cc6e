// The only door to TetGen (AGPL-3): tetrahedralises a closed polygonal surface.
#pragma once
#include <string>
#include <vector>

#include "cvtmesh/engine/domain.hpp"

namespace cvtmesh {

/// A closed surface: points and polygonal facets (each a loop of point indices).
struct Surface {
  std::vector<Vec3> point;
  std::vector<std::vector<int>> facet;
};

/// Runs TetGen with `switches` (e.g. "pq1.414a0.001") plus "Q" (quiet) on
/// the surface and returns the validated Domain named `name`.
Domain tetrahedralize(const Surface& surface, const std::string& switches, const std::string& name);

}  // namespace cvtmesh
