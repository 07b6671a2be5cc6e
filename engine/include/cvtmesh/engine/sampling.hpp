// Initial seeds drawn with probability density rho / int rho (IV-C2, step 1).
#pragma once
#include <cstdint>
#include <vector>

#include "cvtmesh/engine/domain.hpp"
#include "cvtmesh/engine/field.hpp"

namespace cvtmesh {

/// n seeds in the VOI: a tetrahedron is drawn by volume times a density bound,
/// a uniform point in it is kept with probability rho / bound.
std::vector<Vec3> sample_seeds(const Domain& domain, const Field& field, int n, std::uint64_t seed);
/// n seeds in a box, by rejection against a density bound from a 16^3 grid.
std::vector<Vec3> sample_seeds(const Box& box, const Field& field, int n, std::uint64_t seed);

}  // namespace cvtmesh
