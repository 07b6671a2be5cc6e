#include "cvtmesh/merge/merge.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "cvtmesh/engine/descent.hpp"
#include "cvtmesh/engine/error.hpp"
#include "cvtmesh/merge/junction.hpp"
#include "cvtmesh/merge/restricted_energy.hpp"

namespace cvtmesh {

void MergeOptions::validate() const {
  if (!(kappa > 0) || !std::isfinite(kappa)) throw InputError("the merge penalty stiffness must be positive");
  if (max_iterations < 0) throw InputError("merge iterations must be >= 0");
  if (rounds < 1 || rounds > 100) throw InputError("merge rounds must be in 1..100");
  if (band < 0 || band > 20) throw InputError("the merge band must be 0..20 rings");
}

namespace {

// One round: the junction of the current seeds, then the constrained descent.
bool reoptimise_round(const Box& parent, int axis, double cut, const CellEnergy& energy, std::vector<Vec3>& seeds,
                      const SolverOptions& solver, const MergeOptions& options, bool first, MergeReport& report) {
  const Junction junction = find_junction(parent, seeds, axis, cut, options.band, energy.power_sites(seeds));
  if (first) {
    report.junction_seeds = static_cast<int>(junction.moving.size());
    report.ring_seeds = static_cast<int>(junction.ring1.size() + junction.ring2.size());
  }
  if (junction.moving.empty()) return false;
  const double h = std::cbrt(parent.volume() / seeds.size());
  const RestrictedEnergy restricted(parent, energy, seeds, junction, options.kappa, h);
  std::vector<Vec3> x = restricted.initial();
  if (!options.reoptimise || options.max_iterations == 0) {
    const double before = restricted(x).energy;
    if (first) report.energy_before = before;
    report.energy_after = before;
    report.evaluations += 1;
    return false;
  }
  SolverOptions local = solver;
  local.max_iterations = options.max_iterations;
  // The energy test looks back over a window that a merge's few iterations can fill.
  local.window = std::min(solver.window, std::max(1, options.max_iterations / 3));
  // The balls are enforced on every step (each seed's step is shortened to
  // stay inside its ball) rather than through the penalty alone: with balls of
  // a few hundredths of the spacing, penalised steps left them at once, the
  // line search backtracked and the projection below undid most of the gain.
  Balls balls;
  balls.centre = x;
  for (double r : junction.ball_radius) balls.radius.push_back(r * (1 - 1e-9));
  bool late = false;
  const auto go_on = [&](const IterationRecord& rec) {
    late = solver.deadline && std::chrono::steady_clock::now() >= *solver.deadline;
    return !late && (!solver.on_iteration || solver.on_iteration(rec));
  };
  StageResult r = descend(x, restricted, parent, solver.p, local, solver.tolerance * h, go_on, &balls);
  if (r.status == Termination::Stopped && late) r.status = Termination::TimeLimit;
  if (first) report.energy_before = r.initial_energy;
  report.iterations += r.iterations;
  report.evaluations += r.evaluations;
  report.energy_after = r.final_energy;
  report.status = r.status;
  // A seed outside its ball (by rounding) is brought back onto it, so that the
  // Delaunay tetrahedra without a junction seed, and with them every cell
  // beyond V1, stay exactly as they were.
  bool projected = false;
  for (std::size_t m = 0; m < junction.moving.size(); ++m) {
    const Vec3& x0 = seeds[junction.moving[m]];
    const Vec3 d = x[m] - x0;
    const double radius = balls.radius[m];
    projected |= d.norm() > radius;
    seeds[junction.moving[m]] = d.norm() > radius ? Vec3(x0 + d * (radius / d.norm())) : x[m];
  }
  if (projected) {
    std::vector<Vec3> moved;
    for (int i : junction.moving) moved.push_back(seeds[i]);
    report.energy_after = restricted(moved).energy;
    report.evaluations += 1;
  }
  return r.iterations > 0;
}

}  // namespace

MergeReport merge_children(const Box& parent, int axis, double cut, const EnergyModel& model,
                           std::vector<Vec3>& seeds, const SolverOptions& solver, const MergeOptions& options) {
  MergeReport report;
  model.check(Region::of_box(parent));
  const std::unique_ptr<CellEnergy> energy = model.at(solver.p, Derivatives::Gradient);
  for (int round = 0; round < options.rounds; ++round)
    if (!reoptimise_round(parent, axis, cut, *energy, seeds, solver, options, round == 0, report)) break;
  return report;
}

}  // namespace cvtmesh
