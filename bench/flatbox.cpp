// cvtmesh-bench flatbox: Fig. 5 and Tables I-II. A flat box, one cutting
// plane (depth 2), constant anisotropy of ratio 2: gradient-norm and shape-ratio
// statistics and energies of the hierarchical result before and after the
// junction re-optimisation, and of the exact method, side by side.
#include <algorithm>
#include <cmath>

#include "bench.hpp"
#include "cvtmesh/cvtmesh.hpp"
#include "cvtmesh/engine/energy.hpp"
#include "cvtmesh/engine/evaluation.hpp"
#include "cvtmesh/engine/parallel.hpp"
#include "cvtmesh/kdtree/kdtree.hpp"
#include "cvtmesh/merge/junction.hpp"

namespace cvtmesh::bench {

namespace {

nlohmann::json stats(const Statistics& s) { return {{"mean", s.mean}, {"std", s.std}, {"min", s.min}, {"max", s.max}}; }

double median_of(std::vector<double> v) { return median(std::move(v)); }

}  // namespace

nlohmann::json flatbox(const Args& args) {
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
  double hier_seconds = 0;
  Result after;
  hier_seconds = seconds([&] { after = mesh(box, field, opt); });
  opt.method = Method::Exact;
  Result exact;
  const double exact_seconds = seconds([&] { exact = mesh(box, field, opt); });

  // Traces of the cut: junction seeds' gradient norms against the others'.
  const LpEnergy energy(field, p);
  const Evaluation ev = evaluate(Region::voi(box), energy, after.seeds);
  const KdTree tree = split(box.bounding_box(), field, n, SplitOptions{1, 1, 2000, 1e-3, 1, p});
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
  const double jm = median_of(junction_norm), im = median_of(interior_norm);
  return {{"benchmark", "flatbox"},
          {"seeds", n},
          {"p", p},
          {"hierarchical_before", column(before)},
          {"hierarchical_after", column(after)},
          {"exact", column(exact)},
          {"energy_gap_after_vs_exact", after.report.energy / exact.report.energy - 1},
          {"energy_gap_before_vs_exact", before.report.energy / exact.report.energy - 1},
          {"junction_seeds", j.moving.size()},
          {"junction_grad_median", jm},
          {"interior_grad_median", im},
          {"junction_over_interior", jm / im},
          {"hierarchical_seconds", hier_seconds},
          {"exact_seconds", exact_seconds}};
}

}  // namespace cvtmesh::bench
