// OpenFOAM polyMesh writer: a complete case directory that checkMesh reads at
// once (constant/polyMesh/{points,faces,owner,neighbour,boundary} and a minimal
// system/{controlDict,fvSchemes,fvSolution}).
//
// OpenFOAM's conventions: the owner of a face is its lower cell, its normal
// points from owner to neighbour, internal faces come first in upper-triangular
// order (by owner, then neighbour), boundary faces follow, grouped by patch.
#pragma once
#include <string>

#include "cvtmesh/postprocess/polymesh.hpp"

namespace cvtmesh {

/// Writes the case into a temporary directory beside `dir`, then renames it
/// to `dir` (replacing a previous case there). Boundary faces form one patch
/// per surface label, in label order: named as the VOI names the label,
/// otherwise `walls` for label 0 and `surface<label>` for the others; all of
/// type wall. `binary`: OpenFOAM's binary format (faceCompactList, 32-bit
/// labels, 64-bit scalars) instead of ASCII. Cells of more than one region
/// (PolyMesh::cell_region) get one cellZone per region, named region<id>.
/// Throws InputError when
/// the directory cannot be written.
void write_openfoam(const std::string& dir, const PolyMesh& mesh, bool binary = false);

}  // namespace cvtmesh
