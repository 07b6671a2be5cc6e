// Readers of tetrahedral meshes: TetGen .node/.ele, Medit .mesh, Gmsh .msh,
// VTK .vtu/.vtk.
// Each rejects a malformed file with InputError "file:line: expected ...".
#pragma once
#include <string>

#include "cvtmesh/engine/domain.hpp"

namespace cvtmesh {

/// Reads `base.node` and `base.ele` (either path may be given).
Domain read_tetgen(const std::string& path);
/// Reads a Medit .mesh file (Vertices and Tetrahedra sections; refs become regions).
Domain read_medit(const std::string& path);

/// Reads a Gmsh .msh file, ASCII version 2.2 or 4.1 (tetrahedra; physical tags become regions).
Domain read_gmsh(const std::string& path);

/// A built-in spec (box, box:x0,y0,z0,x1,y1,z1, torus, torus:R,r, sphere-hole, cube20),
/// a tetrahedral mesh file (.node, .ele, .mesh, .msh, .vtu, .vtk), or a closed
/// surface (.stl, .off, .obj) tetrahedralised by TetGen with `surface_switches`.
Domain load_domain(const std::string& spec, const std::string& surface_switches = "pq1.414");

}  // namespace cvtmesh
