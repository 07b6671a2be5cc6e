// Algorithm 1 of the OVT paper: rounds of 10 optimisation steps alternate with
// refinement, a site inserted beside every cell that breaks a sampling
// condition (ovt_quality.hpp), until none does; the pipeline then solves to
// convergence and judges the conditions again (Alg. 1's outer loop).
#pragma once
#include <vector>

#include "cvtmesh/cvtmesh.hpp"
#include "cvtmesh/engine/ovt.hpp"

namespace cvtmesh {

/// The sampling conditions of section 3.3 judged on a mesh.
struct SamplingVerdict {
  bool hold = false;        ///< conditions 2-4 hold (3 on the interior cells)
  std::vector<int> split;   ///< the seeds of the cells to split, the worst first
  std::vector<int> by_variation;  ///< every cell's seed, the largest Hessian variation first
  double worst_variation = 0;     ///< the largest variation over gamma
  int hessian_variation = 0, metric_shape = 0, modified_volume = 0;  ///< cells breaking each
};

/// Condition 2 on every cell (variation <= gamma). Condition 3 on the cells
/// with no face on the VOI's boundary: a cell cut by a wall is not round at
/// any size (half a truncated octahedron, the optimal cell, has a ratio of
/// 1.78 against beta_0 = 1.6), so splitting it cannot meet the condition.
/// Condition 4 (max / min of the modified volumes <= beta_1): inserting sites
/// only shrinks cells, so the cells split are those above sqrt(beta_1) times
/// the median; cells too small are left to the optimisation.
SamplingVerdict judge_sampling(const PolyMesh& mesh, const OvtQuality& quality);

/// seeds: refined in place over the VOI by rounds of `round_iterations`
/// descent iterations, each followed by the insertion of one site beside
/// every cell to split, until a round splits fewer than 1% of the cells
/// (what is left is the disturbance of the last splits, which the solve to
/// convergence settles) or max_seeds are reached. solver: the run's, whose
/// callback and deadline the rounds keep; false if they ended a round.
bool refine_ovt(std::vector<Vec3>& seeds, const Domain& domain, const OvtModel& model, const Field::Scalar& rho,
                const SolverOptions& solver, int max_seeds, RefinementSummary& report, int round_iterations = 10);

/// The cells to split after a solve to convergence: the offenders and, where
/// condition 2 fails, as many cells of the largest variation as make N grow
/// by (worst_variation^3 - 1), at most by max_growth: the converged descent
/// spreads inserted sites over the VOI, and a cell's variation scales as
/// N^(-1/3); the bound keeps one outlying cell from overshooting.
std::vector<int> converged_splits(const SamplingVerdict& verdict, int seeds, double max_growth = 0.5);

/// The sites inserted beside the cells of `split` (half a standard deviation
/// of the cell from its seed, along the cell's longest axis), at most `room`.
int insert_sites(std::vector<Vec3>& seeds, const std::vector<int>& split, const Domain& domain, const OvtModel& model,
                 int room);

}  // namespace cvtmesh
