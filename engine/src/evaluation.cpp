#include "cvtmesh/engine/evaluation.hpp"

#include "cvtmesh/engine/parallel.hpp"
#include "cvtmesh/engine/rvd.hpp"

namespace cvtmesh {

Evaluation evaluate(const Region& region, const LpEnergy& energy, const std::vector<Vec3>& seeds) {
  const RestrictedDiagram rvd(region, seeds);
  Evaluation ev;
  const int n = rvd.size();
  ev.cell.resize(n);
  ev.gradient.resize(n);
  parallel_for(n, [&](std::size_t i) {
    thread_local std::vector<ConvexCell> pieces;
    rvd.cell(static_cast<int>(i), pieces);
    ev.cell[i] = energy.integrate(static_cast<int>(i), seeds, pieces);
  });
  for (int i = 0; i < n; ++i) {
    ev.energy += ev.cell[i].energy;
    ev.gradient[i] = ev.cell[i].gradient;
  }
  ev.topology = rvd.neighbours().hash();
  return ev;
}

}  // namespace cvtmesh
