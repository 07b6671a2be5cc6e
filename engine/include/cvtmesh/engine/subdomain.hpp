// One region of a VOI as a VOI of its own (Test 3 of the paper: a model meshed
// region by region), with the maps back to the whole VOI's points and faces,
// so that vertices on an interface get the same name from both sides.
#pragma once
#include <vector>

#include "cvtmesh/engine/domain.hpp"

namespace cvtmesh {

struct SubDomain {
  int region = 0;               ///< the region id in the whole VOI
  Domain domain;                ///< its tetrahedra, kept tetrahedral (no walls)
  std::vector<int> point;       ///< local point -> the whole VOI's point
  std::vector<int> face;        ///< local face -> the whole VOI's face
  std::vector<char> interface;  ///< local face: a boundary face inside the whole VOI
};

/// The distinct region ids of the VOI's tetrahedra, ascending.
std::vector<int> region_ids(const Domain& whole);

/// The tetrahedra of one region. Its outer boundary triangles keep their
/// labels; each interface triangle gets a label of its own, so that it is a
/// facet of its own (BoundaryFacets) and a cell's face on it is convex.
/// Throws InputError naming the region when its tetrahedra do not bound a
/// closed manifold surface (regions touching along an edge only, say).
SubDomain subdomain(const Domain& whole, int region);

}  // namespace cvtmesh
