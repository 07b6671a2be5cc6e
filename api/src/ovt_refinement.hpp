// Algorithm 1 of the OVT paper: rounds of 10 Lloyd iterations alternate with
// refinement, a site inserted beside every cell that breaks a sampling
// condition (ovt_quality.hpp), until none does or the seed budget is spent.
#pragma once
#include <vector>

#include "cvtmesh/cvtmesh.hpp"
#include "cvtmesh/engine/ovt.hpp"

namespace cvtmesh {

struct RefinementReport {
  int rounds = 0;
  int inserted = 0;
  bool conditions_hold = false;  ///< the last round found no offender
};

/// seeds: the starting sites, refined in place (at most max_seeds in all)
/// over the VOI. Each round is `round_iterations` Lloyd iterations.
RefinementReport refine_ovt(std::vector<Vec3>& seeds, const Domain& domain, const OvtModel& model,
                            const Field::Scalar& rho, int max_seeds, int max_rounds = 30, int round_iterations = 10);

}  // namespace cvtmesh
