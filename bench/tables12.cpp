// cvtmesh-bench tables12 (also flatbox): Fig. 5, Fig. 6 and Tables I-II. A
// flat box, one cutting plane (depth 2), constant anisotropy of ratio 2:
// gradient-norm and shape-ratio statistics and energies of the hierarchical
// result before and after the junction re-optimisation, and of the exact
// method, side by side with the paper's columns; the exact method's energy
// history for Fig. 6.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "bench.hpp"
#include "cvtmesh/cvtmesh.hpp"
#include "cvtmesh/engine/energy.hpp"
#include "cvtmesh/engine/evaluation.hpp"
#include "cvtmesh/engine/parallel.hpp"
#include "cvtmesh/kdtree/kdtree.hpp"
#include "cvtmesh/merge/junction.hpp"

namespace cvtmesh::bench {

namespace fs = std::filesystem;

namespace {

nlohmann::json stats(const Statistics& s) { return {{"mean", s.mean}, {"std", s.std}, {"min", s.min}, {"max", s.max}}; }

// Tables I and II of the paper: hierarchical before, after, exact.
nlohmann::json paper_columns() {
  auto column = [](double gm, double gs, double gmin, double gmax, double e, double sm, double ss, double smin,
                   double smax) {
    return nlohmann::json{{"energy", e},
                          {"grad_norm", {{"mean", gm}, {"std", gs}, {"min", gmin}, {"max", gmax}}},
                          {"shape_ratio", {{"mean", sm}, {"std", ss}, {"min", smin}, {"max", smax}}}};
  };
  return {{"hierarchical_before", column(7.672e-6, 1.425e-5, 8.625e-8, 1.388e-4, 2.23457e-5, 1.608, 0.184, 1.014, 2.433)},
          {"hierarchical_after", column(5.570e-6, 7.853e-6, 8.625e-8, 5.225e-5, 2.21946e-5, 1.620, 0.173, 1.021, 2.433)},
          {"exact", column(4.407e-6, 6.819e-6, 6.889e-8, 3.793e-5, 2.21675e-5, 1.631, 0.170, 1.021, 2.358)}};
}

// Targets of the comparisons issue: after re-optimisation, the energy within
// 0.12% of the exact method's and each shape-ratio statistic within 2% of it.
constexpr double energy_target = 0.0012, shape_target = 0.02;

}  // namespace

nlohmann::json tables12(const Args& args) {
  const int n = args.seeds > 0 ? args.seeds : 1000;
  const int p = args.p > 0 ? args.p : 4;
  const ThreadLimit limit(args.threads > 0 ? args.threads : 2);
  const Domain box = load_domain("box:0,0,0,1,1,0.125");
  const Field field = make_field("constant", box);
  Options opt;
  opt.seeds = n;
  opt.solver.p = p;
  opt.method = Method::Hierarchical;
  opt.hierarchical.depth = 2;  // one cut
  opt.hierarchical.leaf_seeds = 1;
  opt.hierarchical.preprocess = Preprocess::None;
  opt.hierarchical.merge.reoptimise = false;
  const Result before = mesh(box, field, opt);
  opt.hierarchical.merge.reoptimise = true;
  Result after;
  const double hier_seconds = seconds([&] { after = mesh(box, field, opt); });
  opt.method = Method::Exact;
  Result exact;
  const double exact_seconds = seconds([&] { exact = mesh(box, field, opt); });

  // Traces of the cut: junction seeds' gradient norms against the others'.
  const LpEnergy energy(field, p);
  const Evaluation ev = evaluate(Region::voi(box), energy, after.seeds);
  SplitOptions cut;  // the hierarchical run's tree: one cut
  cut.max_depth = opt.hierarchical.depth;
  cut.leaf_seeds = opt.hierarchical.leaf_seeds;
  cut.seed = opt.random_seed;
  cut.p = p;
  const KdTree tree = split(box.bounding_box(), field, n, cut);
  const Junction j = find_junction(box.bounding_box(), after.seeds, tree.node[0].axis, tree.node[0].cut);
  std::vector<char> at_junction(after.seeds.size(), 0);
  for (int i : j.moving) at_junction[i] = 1;
  std::vector<double> junction_norm, interior_norm;
  for (std::size_t i = 0; i < after.seeds.size(); ++i)
    (at_junction[i] ? junction_norm : interior_norm).push_back(ev.gradient[i].norm());

  auto column = [](const Result& r) {
    return nlohmann::json{{"energy", r.report.energy}, {"grad_norm", stats(r.report.grad_norm)},
                          {"shape_ratio", stats(r.report.shape_ratio)}, {"valid", r.report.valid}};
  };
  nlohmann::json shape_gap;
  bool shape_met = true;
  for (const char* s : {"mean", "std", "min", "max"}) {
    const double a = column(after)["shape_ratio"][s], e = column(exact)["shape_ratio"][s];
    const double gap = std::abs(a / e - 1);
    shape_gap[s] = gap;
    shape_met = shape_met && gap <= shape_target;
  }
  const double energy_gap = after.report.energy / exact.report.energy - 1;
  // Fig. 6: the exact method's energy against time in its last stage; the
  // hierarchical energies before and after are levels.
  nlohmann::json history = nlohmann::json::array();
  for (const IterationRecord& h : exact.report.history)
    if (h.stage == Stage::Descent && h.p == p) history.push_back({{"seconds", h.seconds}, {"energy", h.energy}, {"refreshed", h.refreshed}});
  const double jm = median(junction_norm), im = median(interior_norm);
  return {{"benchmark", "tables12"},
          {"seeds", n},
          {"p", p},
          {"hierarchical_before", column(before)},
          {"hierarchical_after", column(after)},
          {"exact", column(exact)},
          {"paper", paper_columns()},
          {"energy_gap_after_vs_exact", energy_gap},
          {"energy_gap_before_vs_exact", before.report.energy / exact.report.energy - 1},
          {"shape_ratio_gap_after_vs_exact", shape_gap},
          {"targets",
           {{"energy_gap", energy_target},
            {"shape_ratio_gap", shape_target},
            {"energy_met", std::abs(energy_gap) <= energy_target},
            {"shape_ratio_met", shape_met}}},
          {"junction_seeds", j.moving.size()},
          {"junction_grad_median", jm},
          {"interior_grad_median", im},
          {"junction_over_interior", jm / im},
          {"hierarchical_seconds", hier_seconds},
          {"exact_seconds", exact_seconds},
          {"exact_status", to_string(exact.report.status)},
          {"exact_history", history}};
}

}  // namespace cvtmesh::bench
