#include "hierarchical_seeds.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "cvtmesh/engine/sampling.hpp"
#include "cvtmesh/kdtree/vegas.hpp"
#include "cvtmesh/merge/boundary_polish.hpp"
#include "cvtmesh/merge/density_falloff.hpp"
#include "cvtmesh/merge/hierarchy.hpp"
#include "cvtmesh/merge/voi_reach.hpp"
#include "cvtmesh/postprocess/conformity.hpp"

namespace cvtmesh {

namespace {

// Adds n to the entry `name` of a report's tally (a count or seconds, in
// order of first appearance).
template <class T>
void tally_add(std::vector<std::pair<std::string, T>>& tally, const std::string& name, T n) {
  const auto it = std::find_if(tally.begin(), tally.end(), [&](const auto& x) { return x.first == name; });
  if (it == tally.end()) tally.emplace_back(name, n);
  else it->second += n;
}

}  // namespace

std::vector<Vec3> hierarchical_seeds(const Domain& domain, const Field& field, const Field* shapes,
                                     const EnergyModel& model, const WithFalloff& with_falloff, const Options& options,
                                     Report& report) {
  const Box box = domain.bounding_box();
  // A VOI that fills its box has no outside to fill: its N seeds are the mesh,
  // none is dropped and the boundary needs no polish.
  const bool fills_box = domain.volume() >= box.volume() * (1 - 1e-9);
  int total = options.seeds;
  if (options.hierarchical.preprocess == Preprocess::Seeds && !fills_box) {  // IV-D3 (b): fill the box outside the VOI too
    // With the optimal seed density as the weight (see kdtree.hpp), so that the
    // box outside the VOI is filled as densely as the optimum would fill it.
    const int p = options.solver.p;
    const double in_box = vegas_integrate(box, [&](const Vec3& y) { return seed_density(field, y, p); }, 20000,
                                          options.random_seed).value;
    total = static_cast<int>(std::floor(options.seeds * in_box / integrate_seed_density(field, domain, p)));
    total = std::max(total, options.seeds);
  }
  // IV-D3 (a): a density that falls off away from the VOI keeps seeds near it.
  const double spacing = std::cbrt(box.volume() / options.seeds);
  const Field::Scalar factor =
      options.hierarchical.preprocess == Preprocess::Density ? falloff_factor(domain, 2 * spacing) : Field::Scalar{};
  const Field falloff = factor ? density_falloff(field, factor) : field;
  HierarchyOptions h;
  h.split.max_depth = options.hierarchical.depth;
  h.split.leaf_seeds = options.hierarchical.leaf_seeds;
  h.split.seed = options.random_seed;
  h.split.p = options.solver.p;
  h.solver = options.solver;
  h.merge = options.hierarchical.merge;
  h.seed = options.random_seed;
  if (shapes && !fills_box)
    h.reaches_voi = [&domain, shapes, p = options.solver.p](const KdNode& node, const Box& part) {
      return reaches_voi(domain, *shapes, p, node, part);
    };
  if (options.on_progress)
    h.on_progress = [&options](const HierarchyProgress& hp) {
      Progress p;
      p.seconds = hp.seconds;
      p.remaining_seconds = hp.remaining_seconds;
      p.energy = hp.energy;
      p.hierarchy = &hp;
      return options.on_progress(p);
    };
  const std::unique_ptr<EnergyModel> falloff_model =
      factor ? with_falloff(falloff, factor) : nullptr;
  const HierarchyResult hr = optimise_hierarchy(box, falloff, falloff_model ? *falloff_model : model, total, h);
  const auto t0 = std::chrono::steady_clock::now();
  // The box held more seeds than asked for (pre-processing), and cells on the
  // VOI's boundary keep part of theirs: the N that keep the most are the mesh.
  std::vector<Vec3> kept = drop_low_volume_seeds(domain, box, hr.seeds, options.hierarchical.min_volume,
                                                 report.removed_seeds, static_cast<std::size_t>(options.seeds),
                                                 model.power_sites(hr.seeds));
  const double post = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // Where the clip cut cells or dropped seeds, the boundary cells are re-optimised in the VOI.
  const auto t1 = std::chrono::steady_clock::now();
  if (report.removed_seeds > 0 || !fills_box) {
    const PolishReport polish = polish_boundary(domain, model, kept, options.solver);
    report.polish_seeds = polish.moving_seeds;
    report.polish_iterations = polish.iterations;
    report.polish_evaluations = polish.evaluations;
    report.polish_status = polish.status;
  }
  const double polished = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  report.bounding_box_seeds = total;
  report.leaves = hr.report.leaves;
  report.merges = hr.report.merges;
  report.junction_seeds = hr.report.junction_seeds;
  report.leaf_iterations = hr.report.leaf_iterations;
  report.leaf_evaluations = hr.report.leaf_evaluations;
  report.merge_iterations = hr.report.merge_iterations;
  report.merge_evaluations = hr.report.merge_evaluations;
  report.status = hr.report.status;
  if (report.status == Termination::Converged) report.status = report.polish_status;
  for (std::size_t n = 0; n < hr.tree.node.size(); ++n) {
    const bool leaf = hr.tree.node[n].leaf();
    const Termination status = leaf ? hr.report.leaf_status[n] : hr.report.merge[n].status;
    tally_add(leaf ? report.leaf_status : report.merge_status, hr.report.outside[n] ? "outside_voi" : to_string(status), 1);
  }
  report.stage_seconds = {{"split", hr.report.split_seconds},
                          {"leaves", hr.report.leaves_seconds},
                          {"merges", hr.report.merges_seconds},
                          {"optimise_wall", hr.report.optimise_wall_seconds},
                          {"postprocess", post},
                          {"polish", polished}};
  return kept;
}

void add_hierarchical(Report& into, const Report& part) {
  for (int Report::*count : {&Report::removed_seeds, &Report::bounding_box_seeds, &Report::leaves, &Report::merges,
                             &Report::junction_seeds, &Report::leaf_iterations, &Report::leaf_evaluations,
                             &Report::merge_iterations, &Report::merge_evaluations, &Report::polish_seeds,
                             &Report::polish_iterations, &Report::polish_evaluations})
    into.*count += part.*count;
  if (into.polish_status == Termination::Converged) into.polish_status = part.polish_status;
  if (into.status == Termination::Converged) into.status = part.status;
  auto add = [](auto& tally, const auto& more) {
    for (const auto& [name, n] : more) tally_add(tally, name, n);
  };
  add(into.leaf_status, part.leaf_status);
  add(into.merge_status, part.merge_status);
  add(into.stage_seconds, part.stage_seconds);
}

}  // namespace cvtmesh
