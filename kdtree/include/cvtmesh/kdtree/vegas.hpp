// Integrals of the density over boxes by VEGAS (Lepage 1978), through GSL's
// gsl_monte_vegas: an importance-sampling grid refined over iterations.
#pragma once
#include <cstdint>
#include <functional>

#include "cvtmesh/engine/geometry.hpp"

namespace cvtmesh {

struct Estimate {
  double value = 0;
  double error = 0;  ///< one standard deviation
};

/// int_box f, with `calls` samples per iteration and a fixed random seed, so
/// that the same box always gives the same estimate.
Estimate vegas_integrate(const Box& box, const std::function<double(const Vec3&)>& f, int calls,
                         std::uint64_t seed);

}  // namespace cvtmesh
