#include "cvtmesh/engine/evaluation.hpp"

#include "cvtmesh/engine/parallel.hpp"
#include "cvtmesh/engine/rvd.hpp"

namespace cvtmesh {

Evaluation evaluate(const Region& region, const CellEnergy& energy, const std::vector<Vec3>& seeds) {
  const RestrictedDiagram rvd(region, seeds, energy);
  const Neighbours& nb = rvd.neighbours();
  Evaluation ev;
  const int n = rvd.size();
  ev.cell.resize(n);
  ev.gradient.resize(n);
  std::vector<Vec3> cross(nb.index.size());  // dE_i/dx_k, laid out as the adjacency
  parallel_for(n, [&](std::size_t k) {
    thread_local std::vector<ConvexCell> pieces;
    const int i = rvd.visit(k);
    rvd.cell(i, pieces);
    ev.cell[i] = energy.integrate(i, seeds, pieces, nb, cross.data() + nb.offset[i]);
  });
  for (int i = 0; i < n; ++i) {
    ev.energy += ev.cell[i].energy;
    ev.gradient[i] = ev.cell[i].gradient;
  }
  // Each seed's gradient gathers dE_i/dx_k from its neighbours' cells, in a
  // fixed order (the same sum for any thread count).
  for (int i = 0; i < n; ++i)
    for (int s = nb.offset[i]; s < nb.offset[i + 1]; ++s) ev.gradient[nb.index[s]] += cross[s];
  ev.topology = nb.hash();
  return ev;
}

}  // namespace cvtmesh
