#include "cvtmesh/merge/merge.hpp"

#include <algorithm>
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
  // The penalty is soft: a seed that ended outside its ball is brought back
  // onto it, so that the Delaunay tetrahedra without a junction seed, and
  // with them every cell beyond V1, stay exactly as they were.
  for (std::size_t m = 0; m < junction.moving.size(); ++m) {
    const Vec3& x0 = seeds[junction.moving[m]];
    const Vec3 d = x[m] - x0;
    const double r = junction.ball_radius[m] * (1 - 1e-9);
    seeds[junction.moving[m]] = d.norm() > r ? Vec3(x0 + d * (r / d.norm())) : x[m];
  }
  if (!std::equal(x.begin(), x.end(), junction.moving.begin(),
                  [&](const Vec3& xm, int i) { return xm == seeds[i]; })) {
    std::vector<Vec3> projected;
    for (int i : junction.moving) projected.push_back(seeds[i]);
    report.energy_after = restricted(projected).energy;
  }
  return report;
}

}  // namespace cvtmesh
