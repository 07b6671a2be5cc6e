// One descent stage at a fixed p: preconditioned L-BFGS (or steepest descent)
// with the block-diagonal inverse of eq. (6) as initial inverse Hessian,
// refreshed whenever the Delaunay topology changes, and a strong Wolfe line
// search (Nocedal & Wright, Algorithms 3.5 and 3.6).
// Written here rather than taken from LBFGSpp because LBFGSpp's initial
// Hessian is a scalar; eq. (6) needs a 3x3 block per seed.
#pragma once
#include <chrono>
#include <functional>
#include <vector>

#include "cvtmesh/engine/cell_energy.hpp"
#include "cvtmesh/engine/evaluation.hpp"
#include "cvtmesh/engine/solver.hpp"

namespace cvtmesh {

struct StageResult {
  Termination status = Termination::Converged;
  Criterion criterion = Criterion::None;
  int iterations = 0;
  int evaluations = 0;
  double initial_energy = 0;  ///< at the starting point
  double final_energy = 0;    ///< at the point reached
};

/// What a descent minimises: the energy, its gradient and the eq. (6) blocks
/// (in Evaluation::cell[i].hessian) of the moving points.
using Objective = std::function<Evaluation(const std::vector<Vec3>&)>;

/// Balls that the points may not leave (x_i within radius[i] of centre[i]).
struct Balls {
  std::vector<Vec3> centre;
  std::vector<double> radius;
};

/// The energy test of SolverOptions on a stage's energies (at its start, then
/// after each iteration): over the last w = max(window, ceil(window_fraction k))
/// of its k iterations the energy fell by at most w * energy_tolerance * |E_k|.
bool energy_stalled(const std::vector<double>& energy, const SolverOptions& options);

/// The displacement test of SolverOptions on a stage's largest seed steps
/// (one per iteration): each of the last `window` is below step_tolerance. A
/// single short step, such as a line search's after a small decrease, does
/// not end a stage whose seeds are still on their way.
bool seeds_at_rest(const std::vector<double>& displacement, const SolverOptions& options, double step_tolerance);

/// Minimises objective over x (updated in place); no point leaves `bounds`
/// (the region's bounding box), nor its ball when `balls` is given; p labels
/// the records; a record returning false stops the stage. step_tolerance is absolute.
StageResult descend(std::vector<Vec3>& x, const Objective& objective, const Box& bounds, int p,
                    const SolverOptions& options, double step_tolerance,
                    const std::function<bool(const IterationRecord&)>& record, const Balls* balls = nullptr);

/// The exact method's objective: f_CVT over the whole restricted diagram.
Objective full_objective(const Region& region, const CellEnergy& energy);

/// Lloyd iterations: seeds move to their cells' centroids of mass, the
/// masses and moments of `density` (EnergyModel::lloyd).
StageResult lloyd(std::vector<Vec3>& seeds, const Region& region, const CellEnergy& density,
                  const SolverOptions& options, double step_tolerance,
                  const std::function<bool(const IterationRecord&)>& record);

}  // namespace cvtmesh
