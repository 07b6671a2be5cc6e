// Points in the order of a Hilbert curve through them (CGAL's spatial sort).
#pragma once
#include <vector>

#include "cvtmesh/engine/geometry.hpp"

namespace cvtmesh {

/// The indices of `points` along a Hilbert curve, splitting at medians
/// (CGAL::hilbert_sort): consecutive indices are near each other. The order
/// depends only on the points (sequential and deterministic).
std::vector<int> hilbert_order(const std::vector<Vec3>& points);

}  // namespace cvtmesh
