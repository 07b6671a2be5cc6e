// The hierarchical method's last step: after the one clip by the VOI and the
// removal of low-volume seeds (IV-D3), the cells along the VOI's boundary are
// what no leaf or merge optimised: their seeds were placed for the bounding
// box, and the seeds dropped beside them leave them stretched. The seeds
// whose restricted cells touch the boundary, with their Delaunay neighbours,
// are re-optimised on the restricted diagram in the VOI, every other seed
// fixed: the energy summed over the cells that move with them (the moving
// seeds' and their neighbours'), by the solver's descent and stopping tests.
// Like a merge (eq. 9) with the VOI's boundary as the junction.
#pragma once
#include <optional>
#include <vector>

#include "cvtmesh/engine/cell_energy.hpp"
#include "cvtmesh/engine/descent.hpp"
#include "cvtmesh/engine/domain.hpp"
#include "cvtmesh/engine/solver.hpp"

namespace cvtmesh {

struct PolishReport {
  int moving_seeds = 0;
  double energy_before = 0, energy_after = 0;  ///< of the cells summed
  int iterations = 0, evaluations = 0;
  Termination status = Termination::Converged;
};

/// The seeds whose restricted cells in the VOI touch its boundary, and their Delaunay neighbours.
std::vector<int> boundary_seeds(const Domain& voi, const std::vector<Vec3>& seeds,
                                const std::optional<PowerSites>& power = std::nullopt);

/// The polish's objective of the positions of `moving`: the energy of their
/// cells and their neighbours', on the diagram of all seeds in the VOI (the
/// others fixed at `seeds`, which must outlive it, as energy must).
Objective boundary_objective(const Domain& voi, const CellEnergy& energy, const std::vector<Vec3>& seeds,
                             std::vector<int> moving);

/// seeds: the clipped hierarchical result, updated in place; energy at solver.p;
/// solver's stopping tests, caps, deadline and on_iteration apply.
PolishReport polish_boundary(const Domain& voi, const EnergyModel& energy, std::vector<Vec3>& seeds,
                             const SolverOptions& solver);

}  // namespace cvtmesh
