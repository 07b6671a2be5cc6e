#include "cvtmesh/engine/solver.hpp"
#include "cvtmesh/engine/error.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "cvtmesh/engine/descent.hpp"
#include "cvtmesh/engine/energy.hpp"
#include "cvtmesh/engine/metric_lloyd.hpp"

namespace cvtmesh {

const char* to_string(Termination t) {
  switch (t) {
    case Termination::Converged: return "converged";
    case Termination::MaxIterations: return "max_iterations";
    case Termination::LineSearchFailed: return "line_search_failed";
    case Termination::Stopped: return "stopped";
    case Termination::TimeLimit: return "time_limit";
  }
  return "unknown";
}

const char* to_string(Stage s) { return s == Stage::Lloyd ? "lloyd" : "descent"; }

const char* to_string(Criterion c) {
  switch (c) {
    case Criterion::None: return "none";
    case Criterion::Energy: return "energy";
    case Criterion::Gradient: return "gradient";
    case Criterion::Displacement: return "displacement";
  }
  return "unknown";
}

void SolverOptions::validate() const {
  if (p < 2 || p % 2) throw InputError("p must be an even integer >= 2 (got " + std::to_string(p) + ")");
  if (p > 32) throw InputError("p must be at most 32 (got " + std::to_string(p) + ")");
  if (lloyd_iterations < 0) throw InputError("lloyd iterations must be >= 0");
  if (max_iterations < 0) throw InputError("max iterations must be >= 0");
  if (!(tolerance > 0) || !std::isfinite(tolerance)) throw InputError("tolerance must be positive");
  if (!(energy_tolerance >= 0) || !std::isfinite(energy_tolerance))
    throw InputError("energy tolerance must be >= 0");
  if (!(warm_start_tolerance >= 0) || !std::isfinite(warm_start_tolerance))
    throw InputError("warm-start energy tolerance must be >= 0");
  if (!(gradient_tolerance >= 0) || !std::isfinite(gradient_tolerance))
    throw InputError("gradient tolerance must be >= 0");
  if (window < 1) throw InputError("the energy window must be >= 1 iteration");
  if (!(window_fraction >= 0 && window_fraction < 1))
    throw InputError("the energy window's fraction of the stage must be in [0, 1)");
  if (memory < 1) throw InputError("L-BFGS memory must be >= 1");
}

SolveResult optimise(std::vector<Vec3> seeds, const Region& region, const Field& field,
                     const SolverOptions& options) {
  return optimise(std::move(seeds), region, LpModel(field), options);
}

SolveResult optimise(std::vector<Vec3> seeds, const Region& region, const EnergyModel& model,
                     const SolverOptions& options) {
  options.validate();
  model.check(region);
  SolveResult result;
  const auto start = std::chrono::steady_clock::now();
  bool timed_out = false;
  auto record = [&](IterationRecord r) {
    const auto now = std::chrono::steady_clock::now();
    r.seconds = std::chrono::duration<double>(now - start).count();
    result.history.push_back(r);
    if (options.deadline && now >= *options.deadline) return !(timed_out = true);
    return !options.on_iteration || options.on_iteration(r);
  };
  const double h = std::cbrt(region.volume() / std::max<std::size_t>(seeds.size(), 1));
  const double step_tol = options.tolerance * h;

  bool settled = false;  // a descent stage ended otherwise than converged
  auto add = [&](Stage stage, int p, StageResult s) {
    if (timed_out && s.status == Termination::Stopped) s.status = Termination::TimeLimit;
    result.iterations += s.iterations;
    result.evaluations += s.evaluations;
    result.stages.push_back({stage, p, s.status, s.criterion, s.iterations});
    const bool descent = stage == Stage::Descent;
    const bool stopped = s.status == Termination::Stopped || s.status == Termination::TimeLimit;
    if (!settled && (descent || stopped) && s.status != Termination::Converged) {
      result.status = s.status;
      settled = true;
    }
  };
  SolverOptions warm = options;
  warm.energy_tolerance = options.warm_start_tolerance;
  if (options.lloyd_iterations > 0) {
    const std::optional<Mat3> L = options.lloyd_in_metric ? model.lloyd_metric(region) : std::nullopt;
    add(Stage::Lloyd, 2,
        L ? lloyd_in_metric(seeds, region, *L, *model.lloyd(), warm, step_tol, record)
          : lloyd(seeds, region, *model.lloyd(), warm, step_tol, record));
  }
  auto halted = [&] { return result.status == Termination::Stopped || result.status == Termination::TimeLimit; };
  for (int p = options.progressive ? 2 : options.p; p <= options.p && !halted(); p += 2) {
    const std::unique_ptr<CellEnergy> energy = model.at(p, Derivatives::Total);
    add(Stage::Descent, p, descend(seeds, full_objective(region, *energy), region.box, p, p < options.p ? warm : options,
                              step_tol, record));
  }
  result.seeds = std::move(seeds);
  return result;
}

}  // namespace cvtmesh
