// Reading polyhedral meshes back for `cvtmesh check`: a VTU of polyhedra (or
// tetrahedra), ASCII as cvtmesh and VTK write it, or an OpenFOAM polyMesh
// (ASCII or binary) in a case or polyMesh directory.
#pragma once
#include <string>
#include <vector>

#include "cvtmesh/postprocess/polymesh.hpp"

namespace cvtmesh {

/// Faces of a VTU are matched between cells by their point sets; a face met
/// in the same orientation by two cells, or in more than two cells, is listed
/// in `problems` (the mesh is not conforming). Throws InputError on malformed files.
PolyMesh read_polymesh(const std::string& path, std::vector<std::string>& problems);

}  // namespace cvtmesh
