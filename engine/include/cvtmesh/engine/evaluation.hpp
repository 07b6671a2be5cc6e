// One evaluation of f_CVT over a restricted diagram: every cell computed and
// integrated independently in parallel, results summed in seed order (so the
// value is the same for any thread count).
#pragma once
#include <cstdint>
#include <vector>

#include "cvtmesh/engine/cell_energy.hpp"
#include "cvtmesh/engine/region.hpp"

namespace cvtmesh {

struct Evaluation {
  double energy = 0;
  std::vector<Vec3> gradient;      ///< N, dE/dx_i
  std::vector<CellIntegrals> cell; ///< N
  std::uint64_t topology = 0;      ///< hash of the Delaunay adjacency
};

/// seeds: N points. Evaluates the energy, gradient and per-cell integrals,
/// over cells cut as the energy asks (CellEnergy::cutting).
Evaluation evaluate(const Region& region, const CellEnergy& energy, const std::vector<Vec3>& seeds);

}  // namespace cvtmesh
