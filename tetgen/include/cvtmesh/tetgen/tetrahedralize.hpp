// The only door to TetGen (AGPL-3), an optional part of cvtmesh
// (CVTMESH_WITH_TETGEN): tetrahedralises a closed polygonal surface.
#pragma once
#include <string>

#include "cvtmesh/engine/domain.hpp"
#include "cvtmesh/engine/surface.hpp"

namespace cvtmesh {

/// Runs TetGen with `switches` (e.g. "pq1.414a0.001") plus "Q" (quiet) on
/// the surface and returns the validated Domain named `name`; facet labels
/// become the Domain's surface labels.
Domain tetrahedralize(const Surface& surface, const std::string& switches, const std::string& name);

}  // namespace cvtmesh
