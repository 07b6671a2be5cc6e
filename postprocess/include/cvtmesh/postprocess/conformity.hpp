// The conformity heuristic of the hierarchical method (IV-D3).
// Pre-processing (a): the density is multiplied by a factor that falls off
// away from the VOI, so that seeds stay in or near it. Post-processing: the
// diagram of the seeds is clipped by the VOI once, and the seeds whose clipped
// cells are empty or small are dropped; the caller rebuilds the restricted
// diagram of the rest, which fills the gaps they leave.
#pragma once
#include <optional>
#include <vector>

#include "cvtmesh/engine/delaunay.hpp"
#include "cvtmesh/engine/domain.hpp"
#include "cvtmesh/engine/field.hpp"

namespace cvtmesh {

/// rho'(y) = rho(y) s(y) with s = 1 in the VOI and max(floor, exp(-(d/length)^2))
/// outside, d the distance to the VOI's boundary. s is tabulated on a 48^3 grid
/// over the bounding box and interpolated trilinearly (cheap at every cubature
/// point, continuous). M keeps its frame and magnitudes, eq. (10) rescaling it.
/// The returned field refers to `field`, which must outlive it.
Field density_falloff(const Field& field, const Domain& voi, double length, double floor = 1e-3);

/// seeds: points optimised over box. Keeps seed i when its cell clipped by
/// the VOI keeps at least `threshold` of the volume its cell has in the box
/// (a relative test: cells are small where rho is large), and of those at most
/// `at_most`, the ones that keep the largest fractions (ties by index), in
/// their order. removed: how many were dropped. Cells of the seeds' Voronoi
/// diagram, or of the power diagram of `power` (one site per seed).
std::vector<Vec3> drop_low_volume_seeds(const Domain& voi, const Box& box, const std::vector<Vec3>& seeds,
                                        double threshold, int& removed,
                                        std::size_t at_most = static_cast<std::size_t>(-1),
                                        const std::optional<PowerSites>& power = std::nullopt);

}  // namespace cvtmesh
