// Algorithm 1 of the OVT paper: rounds of 10 optimisation steps alternate with
// refinement, a site inserted beside every cell that breaks a sampling
// condition (ovt_quality.hpp); then the solve to convergence, whose mesh is
// judged again (Alg. 1's outer loop).
#pragma once
#include <functional>
#include <vector>

#include "cvtmesh/cvtmesh.hpp"
#include "cvtmesh/engine/ovt.hpp"

namespace cvtmesh {

/// The pipeline's solve to convergence of the given seeds, and its mesh.
using ConvergedSolve = std::function<Result(std::vector<Vec3> seeds)>;

/// From `seeds`, refinement rounds (the run's `rounds` solver options, whose
/// progress callback and deadline they keep) and converged solves, until the
/// converged mesh meets the sampling conditions, a converged solve does not
/// halve the offenders of the one before, `budget` seeds are reached, or a
/// solve ends unconverged. Returns the last converged result; `summary` says
/// how it ended and `quality` holds that result's sampling conditions.
Result refine_ovt(std::vector<Vec3> seeds, const Domain& domain, const OvtModel& model, const Field::Scalar& rho,
                  const SolverOptions& rounds, int budget, const ConvergedSolve& solve, RefinementSummary& summary,
                  OvtQuality& quality);

}  // namespace cvtmesh
