// The post-processing of the hierarchical method's conformity heuristic
// (IV-D3; its pre-processing is in merge/density_falloff.hpp): the diagram of
// the seeds is clipped by the VOI once, and the seeds whose clipped cells are
// empty or small are dropped; the caller rebuilds the restricted diagram of
// the rest, which fills the gaps they leave.
#pragma once
#include <optional>
#include <vector>

#include "cvtmesh/engine/delaunay.hpp"
#include "cvtmesh/engine/domain.hpp"

namespace cvtmesh {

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
