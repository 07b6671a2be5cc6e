#include "cvtmesh/merge/merge.hpp"

#include <cmath>

#include "cvtmesh/engine/descent.hpp"
#include "cvtmesh/engine/error.hpp"
#include "cvtmesh/merge/junction.hpp"
#include "cvtmesh/merge/restricted_energy.hpp"

namespace cvtmesh {

void MergeOptions::validate() const {
  if (!(kappa > 0) || !std::isfinite(kappa)) throw InputError("the merge penalty stiffness must be positive");
  if (max_iterations < 0) throw InputError("merge iterations must be >= 0");
}

MergeReport merge_children(const Box& parent, int axis, double cut, const Field& field, std::vector<Vec3>& seeds,
                           const SolverOptions& solver, const MergeOptions& options) {
  MergeReport report;
  const Junction junction = find_junction(parent, seeds, axis, cut);
  report.junction_seeds = static_cast<int>(junction.moving.size());
  report.ring_seeds = static_cast<int>(junction.ring1.size() + junction.ring2.size());
  if (junction.moving.empty()) return report;
  const double h = std::cbrt(parent.volume() / seeds.size());
  const LpEnergy energy(field, solver.p, solver.cubature_margin);
  const RestrictedEnergy restricted(parent, energy, seeds, junction, options.kappa, h);
  std::vector<Vec3> x = restricted.initial();
  report.energy_before = restricted(x).energy;
  report.energy_after = report.energy_before;
  if (!options.reoptimise || options.max_iterations == 0) return report;
  SolverOptions local = solver;
  local.max_iterations = options.max_iterations;
  double last = report.energy_before;
  const StageResult r = descend(x, restricted, solver.p, local, solver.tolerance * h,
                                [&](const IterationRecord& rec) { last = rec.energy; });
  report.iterations = r.iterations;
  report.evaluations = r.evaluations + 1;
  report.energy_after = last;
  for (std::size_t m = 0; m < junction.moving.size(); ++m) seeds[junction.moving[m]] = x[m];
  return report;
}

}  // namespace cvtmesh
