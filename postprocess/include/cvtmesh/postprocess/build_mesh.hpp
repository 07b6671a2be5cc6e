// From a restricted diagram to a PolyMesh. Vertices are named by the planes
// they lie on (seeds, walls, VOI faces/edges/points): two cells that share a
// vertex compute the same name, so faces glue exactly, with no tolerance.
// Pieces of one cell in a general VOI are joined: faces on inner VOI faces
// vanish, bisector faces are merged and lose the vertices that inner VOI
// faces introduced.
#pragma once
#include <vector>

#include "cvtmesh/engine/region.hpp"
#include "cvtmesh/postprocess/polymesh.hpp"

namespace cvtmesh {

/// seeds: N points. Returns one cell per seed whose restricted cell is not empty.
PolyMesh build_mesh(const Region& region, const std::vector<Vec3>& seeds);

}  // namespace cvtmesh
