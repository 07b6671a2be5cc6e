// The exact method's solver (IV-C): Lloyd iterations on the density, then a
// preconditioned quasi-Newton descent (L-BFGS, or steepest descent) with
// strong Wolfe steps, p raised progressively from 2 to the target (IV-C2).
#pragma once
#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "cvtmesh/engine/cell_energy.hpp"
#include "cvtmesh/engine/field.hpp"
#include "cvtmesh/engine/region.hpp"

namespace cvtmesh {

enum class Descent { LBFGS, Steepest };
enum class Termination { Converged, MaxIterations, LineSearchFailed, Stopped, TimeLimit };
const char* to_string(Termination t);
/// Which test ended a converged stage.
enum class Criterion { None, Energy, Gradient, Displacement };
const char* to_string(Criterion c);
/// The optimisation stages: Lloyd rounds, then one descent per p.
enum class Stage { Lloyd, Descent };
const char* to_string(Stage s);

/// One accepted iteration.
struct IterationRecord {
  Stage stage = Stage::Descent;
  int p = 2;
  int iteration = 0;  ///< within the stage
  double seconds = 0; ///< since the solve started
  double energy = 0;  ///< at the configuration reached (f_dens for Lloyd)
  double grad_norm = 0;
  double displacement = 0;  ///< max_i |x_i^new - x_i^old|
  /// The eq. (6) preconditioner was rebuilt after this iteration (the Delaunay topology changed).
  bool refreshed = false;
};

struct SolverOptions {
  int p = 2;                 ///< target power, even >= 2
  int lloyd_iterations = 20; ///< 0 skips Lloyd
  /// Lloyd on the cells of the energy's metric where it has one (a uniform
  /// anisotropy, EnergyModel::lloyd_metric), else on the Euclidean cells.
  bool lloyd_in_metric = true;
  int max_iterations = 1000; ///< per descent stage, a safety net
  /// A stage has converged when the first of three tests holds (caps are a safety net):
  /// - energy: over the last w iterations it fell by at most
  ///   w * energy_tolerance * |E| (relative decrease per iteration), where
  ///   w = max(window, ceil(window_fraction * k)) after k iterations of the
  ///   stage: a long stage stops only after a stall of that fraction of its
  ///   length (a quarter), so that the bursts in which anisotropic energies
  ///   fall (BD) do not end it on the plateau before one;
  /// - gradient: |grad E| <= gradient_tolerance * |grad E| at the stage's start;
  /// - displacement: the largest seed step stayed below tolerance * (volume / N)^(1/3)
  ///   over the last `window` iterations.
  /// Lloyd and the stages below the target p are warm starts of the last stage:
  /// they use warm_start_tolerance in the energy test instead.
  double energy_tolerance = 1e-5;
  double warm_start_tolerance = 2e-4;
  double gradient_tolerance = 1e-3;
  int window = 10;
  double window_fraction = 0.25;
  double tolerance = 1e-3;
  Descent descent = Descent::LBFGS;
  int memory = 7;             ///< L-BFGS pairs
  bool progressive = true;    ///< p = 2, 4, ..., target; else the target only
  /// Progress callback after every accepted iteration; returning false stops
  /// the solve there (status Stopped), with the seeds of that iteration.
  std::function<bool(const IterationRecord&)> on_iteration;
  /// If set, the solve ends after the first iteration past it (status
  /// TimeLimit), with the seeds of that iteration.
  std::optional<std::chrono::steady_clock::time_point> deadline;
  /// Throws InputError naming the first invalid option.
  void validate() const;
};

/// How one stage ended.
struct StageSummary {
  Stage stage = Stage::Descent;
  int p = 2;
  Termination status = Termination::Converged;
  Criterion criterion = Criterion::None;  ///< for a converged stage
  int iterations = 0;
};

struct SolveResult {
  std::vector<Vec3> seeds;
  std::vector<IterationRecord> history;
  std::vector<StageSummary> stages;
  int iterations = 0;   ///< accepted iterations, all stages
  int evaluations = 0;  ///< energy+gradient evaluations, all stages
  /// Converged when every descent stage converged, else the first other
  /// ending among them (Lloyd is a warm start of lloyd_iterations at most; a
  /// stop during it is reported too).
  Termination status = Termination::Converged;
};

/// seeds: initial N points. Runs Lloyd then the progressive descent of energy.
SolveResult optimise(std::vector<Vec3> seeds, const Region& region, const EnergyModel& energy,
                     const SolverOptions& options);
/// The same with the continuous Lp-CVT energy of field (LpModel).
SolveResult optimise(std::vector<Vec3> seeds, const Region& region, const Field& field,
                     const SolverOptions& options);

}  // namespace cvtmesh
