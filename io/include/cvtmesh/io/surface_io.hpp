// Closed surfaces users already have, tetrahedralised through TetGen when
// cvtmesh is built with it (CVTMESH_WITH_TETGEN, the default): STL
// (ASCII or binary; solids of a multi-solid file become named labels), OFF,
// and OBJ (groups and objects become named labels). Points with identical
// coordinates are merged. Each reader names the line of a malformed entry.
#pragma once
#include <string>

#include "cvtmesh/engine/domain.hpp"
#include "cvtmesh/engine/surface.hpp"

namespace cvtmesh {

/// Reads path by its extension (.stl, .off, .obj) and checks that the surface
/// is closed and consistently oriented: every edge in exactly two facets, once
/// each way. Throws InputError otherwise.
Surface read_surface(const std::string& path);

/// TetGen's default switches for a surface: a quality mesh (radius-edge ratio
/// 1.414), no volume bound, so the VOI stays coarse and clipping cheap.
constexpr const char* kSurfaceSwitches = "pq1.414";

/// Whether this cvtmesh tetrahedralises surfaces (was built with TetGen).
bool surfaces_supported();

/// read_surface, then TetGen with `switches`. Built without TetGen, it
/// throws InputError saying so once the surface is read.
Domain tetrahedralize_surface(const std::string& path, const std::string& switches = kSurfaceSwitches);

}  // namespace cvtmesh
