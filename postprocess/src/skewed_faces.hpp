// Merging of a cell's skewed boundary faces across bends of a faceted
// curved surface (BoundaryMerge).
#pragma once
#include <vector>

#include "cell_polygons.hpp"

namespace cvtmesh {

// Repeatedly merges the most skewed boundary polygon above merge.max_skewness
// (or with an inverted pyramid) with the neighbouring boundary polygon
// (sharing an edge, on facets of the same label that meet at a bend of at most
// the feature angle) that gives the least skewed simple loop, while that
// lowers its skewness. Returns the merged faces' volume minus the pieces'.
double merge_skewed_boundary_faces(CellPolygons& cell, const std::vector<char>& interior,
                                   const BoundaryFacets& facets, const BoundaryMerge& merge, int& merged);

}  // namespace cvtmesh
