#include "ovt_refinement.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "cvtmesh/engine/evaluation.hpp"
#include "cvtmesh/postprocess/build_mesh.hpp"
#include "cvtmesh/postprocess/mesh_check.hpp"

namespace cvtmesh {

namespace {

const std::vector<double>& array(const OvtQuality& q, const char* name) {
  for (const CellArray& a : q.cell_data)
    if (a.name == name) return a.value;
  throw std::logic_error(std::string("no OVT measure ") + name);
}

double median(std::vector<double> v) {
  const auto middle = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), middle, v.end());
  return *middle;
}

// The sampling conditions of section 3.3 judged on a mesh.
struct SamplingVerdict {
  bool hold = false;              // conditions 2-4 hold (3 on the interior cells)
  std::vector<int> split;         // the seeds of the cells to split, the worst first
  std::vector<int> by_variation;  // every cell's seed, the largest Hessian variation first
  double worst_variation = 0;     // the largest variation over gamma
  int hessian_variation = 0, metric_shape = 0;  // cells beyond gamma, interior cells beyond beta_0
};

// Condition 2 on every cell (variation <= gamma). Condition 3 on the cells
// with no face on the VOI's boundary: a cell cut by a wall is not round at
// any size (half a truncated octahedron, the optimal cell, has a ratio of
// 1.78 against beta_0 = 1.6), so splitting it cannot meet the condition.
// Condition 4 (max / min of the modified volumes <= beta_1): inserting sites
// only shrinks cells, so the cells split are those above sqrt(beta_1) times
// the median; cells too small are left to the optimisation.
SamplingVerdict judge_sampling(const PolyMesh& mesh, const OvtQuality& quality) {
  const std::vector<double>& variation = array(quality, "hessian_variation");
  const std::vector<double>& shape = array(quality, "metric_shape_ratio");
  const std::vector<double>& volume = array(quality, "modified_volume");
  const int cells = mesh.cell_count();
  std::vector<char> on_wall(cells, 0);
  for (int face = 0; face < mesh.face_count(); ++face)
    if (mesh.neighbour[face] < 0) on_wall[mesh.owner[face]] = 1;
  SamplingVerdict v;
  if (cells == 0) return v;
  const auto [smallest, largest] = std::minmax_element(volume.begin(), volume.end());
  const double too_large = std::sqrt(OvtQuality::beta1) * median(volume);
  std::vector<std::pair<double, int>> worst;  // how far beyond its worst condition (> 1: to split)
  for (int c = 0; c < cells; ++c) {
    const double g = variation[c] / OvtQuality::gamma, b0 = on_wall[c] ? 0.0 : shape[c] / OvtQuality::beta0,
                 b1 = volume[c] / too_large;
    v.hessian_variation += variation[c] > OvtQuality::gamma;
    v.metric_shape += b0 > 1;
    const double w = std::max({g, b0, b1});
    if (w > 1) worst.emplace_back(-w, mesh.cell_seed[c]);
  }
  std::sort(worst.begin(), worst.end());
  for (const auto& [badness, seed] : worst) v.split.push_back(seed);
  std::vector<std::pair<double, int>> varied;
  for (int c = 0; c < cells; ++c) varied.emplace_back(-variation[c], mesh.cell_seed[c]);
  std::sort(varied.begin(), varied.end());
  for (const auto& [minus, seed] : varied) v.by_variation.push_back(seed);
  v.worst_variation = -varied.front().first / OvtQuality::gamma;
  v.hold = v.hessian_variation == 0 && v.metric_shape == 0 && *largest <= OvtQuality::beta1 * *smallest;
  return v;
}

// The cells to split after a solve to convergence: the offenders and, where
// condition 2 fails, as many cells of the largest variation as make N grow
// by (worst_variation^3 - 1), at most by half: the converged descent spreads
// inserted sites over the VOI, and a cell's variation scales as N^(-1/3);
// the bound keeps one outlying cell from overshooting.
std::vector<int> converged_splits(const SamplingVerdict& verdict, int seeds) {
  constexpr double max_growth = 0.5;
  std::vector<int> split = verdict.split;
  if (verdict.hessian_variation == 0) return split;
  const double grow = std::min(std::pow(verdict.worst_variation, 3) - 1, max_growth);
  const auto wanted = std::min(verdict.by_variation.size(), static_cast<std::size_t>(std::ceil(grow * seeds)));
  std::vector<char> chosen(static_cast<std::size_t>(seeds), 0);
  for (int i : split) chosen[i] = 1;
  for (std::size_t k = 0; k < wanted; ++k)
    if (!chosen[verdict.by_variation[k]]) chosen[verdict.by_variation[k]] = 1, split.push_back(verdict.by_variation[k]);
  return split;
}

// Sites inserted beside the cells of `split`, at most `room`.
int insert_sites(std::vector<Vec3>& seeds, const std::vector<int>& split, const Domain& domain, const OvtModel& model,
                 int room) {
  const auto shape = model.at(2, Derivatives::None, Moments::Second);
  const Evaluation ev = evaluate(Region::voi(domain), *shape, seeds);
  const std::size_t before = seeds.size();
  for (const int i : split) {
    if (static_cast<int>(seeds.size() - before) >= room) break;
    // Half a standard deviation from the seed along the cell's longest axis:
    // the next round's iterations split the cell between the two sites.
    const Eigen::SelfAdjointEigenSolver<Mat3> eig(ev.cell[i].covariance);
    const Vec3 axis = eig.eigenvectors().col(2) * std::sqrt(std::max(eig.eigenvalues()[2], 0.0));
    for (const Vec3& y : {Vec3(seeds[i] + 0.5 * axis), Vec3(seeds[i] - 0.5 * axis)})
      if (domain.locate(y) >= 0) {  // a boundary cell's other side may be outside the VOI
        seeds.push_back(y);
        break;
      }
  }
  return static_cast<int>(seeds.size() - before);
}

// Rounds of `round_iterations` descent iterations, each followed by the
// insertion of one site beside every cell to split, until a round splits
// fewer than 1% of the cells (what is left is the disturbance of the last
// splits, which the solve to convergence settles) or max_seeds are reached.
// False if the solver's callback or deadline ended a round.
bool refinement_rounds(std::vector<Vec3>& seeds, const Domain& domain, const OvtModel& model, const Field::Scalar& rho,
                       const SolverOptions& solver, int max_seeds, RefinementSummary& report) {
  constexpr int round_iterations = 10;
  constexpr double round_end = 0.01;
  const Region region = Region::voi(domain);
  SolverOptions round = solver;
  // Exactly round_iterations steps of the descent: the paper's rounds are
  // Lloyd's, L-BFGS settles the splits with fewer insertions (README).
  round.lloyd_iterations = 0;
  round.max_iterations = round_iterations;
  round.energy_tolerance = 0;
  round.gradient_tolerance = 0;
  round.tolerance = std::numeric_limits<double>::min();
  while (static_cast<int>(seeds.size()) < max_seeds) {
    SolveResult solved = optimise(std::move(seeds), region, model, round);
    seeds = std::move(solved.seeds);
    ++report.rounds;
    if (solved.status == Termination::Stopped || solved.status == Termination::TimeLimit) return false;
    const PolyMesh mesh = build_mesh(region, seeds, {}, model.power_sites(seeds));
    const MeshCheck check = check_mesh(mesh, -1);
    const SamplingVerdict v =
        judge_sampling(mesh, assess_ovt_quality(mesh, seeds, check.cell_volume, model.function(), domain, rho));
    if (static_cast<double>(v.split.size()) < round_end * static_cast<double>(seeds.size())) return true;
    const int added = insert_sites(seeds, v.split, domain, model, max_seeds - static_cast<int>(seeds.size()));
    report.inserted += added;
    if (added == 0) return true;
  }
  return true;
}

}  // namespace

Result refine_ovt(std::vector<Vec3> seeds, const Domain& domain, const OvtModel& model, const Field::Scalar& rho,
                  const SolverOptions& rounds, int budget, const ConvergedSolve& solve, RefinementSummary& summary,
                  OvtQuality& quality) {
  // The descent can leave a few cells beyond a threshold at any N (a local
  // minimum, or the optimum's spread of the sites inserted beside them):
  // the loop also ends when a converged solve does not halve the offenders.
  std::size_t offenders = std::numeric_limits<std::size_t>::max();
  for (;;) {
    const bool rounds_ended = refinement_rounds(seeds, domain, model, rho, rounds, budget, summary);
    Result out = solve(std::move(seeds));
    ++summary.converged_solves;
    quality = assess_ovt_quality(out.mesh, out.seeds, check_mesh(out.mesh, -1).cell_volume, model.function(), domain, rho);
    const SamplingVerdict v = judge_sampling(out.mesh, quality);
    summary.conditions_hold = v.hold;
    summary.over_gamma = v.hessian_variation;
    summary.over_beta0 = v.metric_shape;
    const int room = budget - static_cast<int>(out.seeds.size());
    if (v.hold)
      summary.end = "conditions_hold";
    else if (!rounds_ended || out.report.status != Termination::Converged)
      summary.end = "not_converged";
    else if (room <= 0)
      summary.end = "budget";
    else if (v.split.empty() || 2 * v.split.size() > offenders)
      summary.end = "no_progress";
    if (!summary.end.empty()) return out;
    offenders = v.split.size();
    seeds = out.seeds;
    summary.inserted += insert_sites(seeds, converged_splits(v, static_cast<int>(seeds.size())), domain, model, room);
  }
}

}  // namespace cvtmesh
