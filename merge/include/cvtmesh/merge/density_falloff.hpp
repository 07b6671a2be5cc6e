// The pre-processing (a) of the hierarchical method's conformity heuristic
// (IV-D3): the density is multiplied by a factor that falls off away from the
// VOI, so that the seeds optimised over its bounding box stay in or near it.
#pragma once
#include "cvtmesh/engine/domain.hpp"
#include "cvtmesh/engine/field.hpp"

namespace cvtmesh {

/// The factor s(y): 1 in the VOI and max(floor, exp(-(d/length)^2)) outside,
/// d the distance to the VOI's boundary. s is tabulated on a 48^3 grid over
/// the bounding box and interpolated trilinearly (cheap at every cubature
/// point, continuous); the returned callable holds its table.
Field::Scalar falloff_factor(const Domain& voi, double length, double floor = 1e-3);

/// rho'(y) = rho(y) s(y), s a falloff_factor. M keeps its frame and
/// magnitudes, eq. (10) rescaling it. The returned field refers to `field`,
/// which must outlive it.
Field density_falloff(const Field& field, Field::Scalar factor);

}  // namespace cvtmesh
