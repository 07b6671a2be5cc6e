// The conformity post-processing of the hierarchical method (IV-D3): the
// diagram of the seeds is clipped by the VOI once, and the seeds whose
// clipped cells are empty or small are dropped; the caller rebuilds the
// restricted diagram of the rest, which fills the gaps they leave.
#pragma once
#include <vector>

#include "cvtmesh/engine/domain.hpp"

namespace cvtmesh {

/// seeds: N points. Keeps seed i when its cell in the VOI has a volume of at
/// least threshold * |VOI| / N. removed: how many were dropped.
std::vector<Vec3> drop_low_volume_seeds(const Domain& voi, const std::vector<Vec3>& seeds, double threshold,
                                        int& removed);

}  // namespace cvtmesh
