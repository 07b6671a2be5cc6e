// A merge of two sibling nodes (IV-D2): concatenate their seeds, then
// re-optimise the junction seeds alone on the restricted energy (eq. 9).
#pragma once
#include <vector>

#include "cvtmesh/engine/cell_energy.hpp"
#include "cvtmesh/engine/solver.hpp"

namespace cvtmesh {

struct MergeOptions {
  bool reoptimise = true;  ///< false: concatenation only (the "before" of Tables I-II)
  double kappa = 100;      ///< penalty stiffness outside the constraint balls
  int max_iterations = 300;  ///< per round, a safety net: rounds stop by the solver's convergence tests
  /// Rounds of re-optimisation: each finds the junction and its constraint
  /// balls anew around the seeds' current places, so that junction seeds can
  /// travel farther than one ball (often a small fraction of the spacing in a
  /// near-regular CVT) while every round keeps the cells beyond V1 unchanged.
  /// One by default, as in the paper: on BD at N = 100,000 three rounds made
  /// the merges cost more than the leaves.
  int rounds = 1;
  /// Rings of Delaunay neighbours added to V-bar: the balls then bound only
  /// the band's outer seeds, and the seeds inside it relax the layers that
  /// the children's box walls left. 0 (the paper's V-bar) by default: on the
  /// cube and TC at N = 20,000 a band bought less energy per second than
  /// larger leaves (README, Status).
  int band = 0;
  void validate() const;   ///< throws InputError
};

struct MergeReport {
  int junction_seeds = 0;      ///< |V-bar| of the first round
  int ring_seeds = 0;          ///< |V1| + |V2|
  double energy_before = 0;    ///< f_restrict at the concatenated seeds (first round)
  double energy_after = 0;     ///< f_restrict after the last round (its own junction)
  int iterations = 0, evaluations = 0;
  /// Of the last round's descent (Converged when no junction or no re-optimisation).
  Termination status = Termination::Converged;
};

/// seeds: both children's seeds, concatenated; updated in place. energy: what
/// each cell integrates (at solver.p); solver gives the stopping tests; its
/// deadline and on_iteration stop the descent (status time_limit or stopped).
MergeReport merge_children(const Box& parent, int axis, double cut, const EnergyModel& energy,
                           std::vector<Vec3>& seeds, const SolverOptions& solver, const MergeOptions& options);

}  // namespace cvtmesh
