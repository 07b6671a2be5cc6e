// cvtmesh-bench depths: the exact method against the hierarchical one at
// depths 1, 4 and 8 on one case, in one run: times, energies and their ratios,
// the same ratios at equal energy, and the hierarchical speed-up from 1 to 2
// threads at the deepest depth.
//
// At equal energy: the exact method's time to reach, in its last stage, an
// energy within 1% of the hierarchical result's. Where its default run stops
// above that, its last stage is continued from its seeds (L-BFGS at the target
// p, memory restarted) until it gets there or --match-iter iterations pass.
#include <optional>

#include "bench.hpp"
#include "cvtmesh/cvtmesh.hpp"
#include "cvtmesh/engine/parallel.hpp"
#include "cases.hpp"

namespace cvtmesh::bench {

namespace {

constexpr double energy_tolerance = 0.01;

// The pipeline's seconds at which the exact run first reached `target` in its
// last stage (p = target p), or nothing.
std::optional<double> seconds_to(const Report& r, double pipeline_seconds, double target) {
  if (r.history.empty()) return std::nullopt;
  const double outside = pipeline_seconds - r.history.back().seconds;  // sampling, final mesh
  for (const IterationRecord& h : r.history)
    if (h.stage == Stage::Descent && h.p == r.p && h.energy <= target) return outside + h.seconds;
  return std::nullopt;
}

}  // namespace

nlohmann::json depths(const Args& args) {
  const cli::Case& c = cli::find_case(args.case_name.empty() ? "BD" : args.case_name);
  const int n = args.seeds > 0 ? args.seeds : c.seeds;
  const int p = args.p > 0 ? args.p : c.p;
  const Domain domain = load_domain(c.domain);
  const Field field = make_field(c.field, domain);
  Options opt;
  opt.seeds = n;
  opt.solver.p = p;
  opt.threads = args.threads > 0 ? args.threads : 2;

  Result exact_result;
  auto run = [&](const std::string& method, int depth, int threads) {
    Options o = opt;
    o.method = parse_method(method);
    o.hierarchical.depth = depth;
    o.threads = threads;
    if (method == "hierarchical") {
      if (args.hier_max_iter >= 0) o.solver.max_iterations = args.hier_max_iter;
      if (args.hier_lloyd_iter >= 0) o.solver.lloyd_iterations = args.hier_lloyd_iter;
      if (args.hier_merge_iter >= 0) o.hierarchical.merge.max_iterations = args.hier_merge_iter;
      if (args.leaf_seeds > 0) o.hierarchical.leaf_seeds = args.leaf_seeds;
    }
    Result res;
    const double s = seconds([&] { res = mesh(domain, field, o); });
    const Report& r = res.report;
    nlohmann::json j = {{"method", method}, {"threads", threads}, {"seconds", s}, {"energy", r.energy},
                        {"cells", r.cells}, {"valid", r.valid}, {"shape_ratio_mean", r.shape_ratio.mean},
                        {"grad_norm_mean", r.grad_norm.mean}};
    if (method == "hierarchical") {
      j["depth"] = depth;
      j["leaves"] = r.leaves;
      j["junction_seeds"] = r.junction_seeds;
      for (const auto& [stage, sec] : r.stage_seconds) j["stage_seconds"][stage] = sec;
    } else {
      j["iterations"] = r.iterations;
      j["status"] = to_string(r.status);
      exact_result = std::move(res);
    }
    return j;
  };
  nlohmann::json out = {{"benchmark", "depths"}, {"case", c.name}, {"seeds", n}, {"p", p}};
  nlohmann::json hier_options = nlohmann::json::object();
  if (args.hier_max_iter >= 0) hier_options["max_iter"] = args.hier_max_iter;
  if (args.hier_lloyd_iter >= 0) hier_options["lloyd_iter"] = args.hier_lloyd_iter;
  if (args.hier_merge_iter >= 0) hier_options["merge_iter"] = args.hier_merge_iter;
  if (args.leaf_seeds > 0) hier_options["leaf_seeds"] = args.leaf_seeds;
  out["hierarchical_options"] = hier_options;
  const nlohmann::json exact = run("exact", 0, opt.threads);
  const double exact_seconds = exact["seconds"].get<double>();
  out["exact"] = exact;
  for (int depth : args.depths) {
    nlohmann::json h = run("hierarchical", depth, opt.threads);
    h["speedup_vs_exact"] = exact_seconds / h["seconds"].get<double>();
    h["energy_ratio_vs_exact"] = h["energy"].get<double>() / exact["energy"].get<double>();
    out["hierarchical"].push_back(h);
  }

  if (args.match_iter > 0 && !args.depths.empty()) {
    // Each depth's target, met by the default run or by the continuation.
    std::vector<double> target;
    std::vector<std::optional<double>> reached;
    for (const auto& h : out["hierarchical"]) {
      target.push_back((1 + energy_tolerance) * h["energy"].get<double>());
      reached.push_back(seconds_to(exact_result.report, exact_seconds, target.back()));
    }
    const double lowest = *std::min_element(target.begin(), target.end());
    nlohmann::json cont = {{"iterations", 0}, {"energy", exact["energy"]}};
    if (exact["energy"].get<double>() > lowest) {
      SolverOptions s = opt.solver;
      s.lloyd_iterations = 0;
      s.progressive = false;
      s.max_iterations = args.match_iter;
      s.on_iteration = [&](const IterationRecord& rec) {
        for (std::size_t k = 0; k < target.size(); ++k)
          if (!reached[k] && rec.energy <= target[k]) reached[k] = exact_seconds + rec.seconds;
        return rec.energy > lowest;
      };
      const ThreadLimit limit(opt.threads);
      const SolveResult r = optimise(exact_result.seeds, Region::voi(domain), field, s);
      cont = {{"iterations", r.iterations},
              {"energy", r.history.empty() ? exact["energy"].get<double>() : r.history.back().energy},
              {"seconds", r.history.empty() ? 0.0 : r.history.back().seconds},
              {"status", to_string(r.status)}};
    }
    cont["max_iterations"] = args.match_iter;
    out["exact_continued"] = cont;
    for (std::size_t k = 0; k < target.size(); ++k) {
      nlohmann::json& h = out["hierarchical"][k];
      nlohmann::json eq = {{"target_energy", target[k]}};
      const double hs = h["seconds"].get<double>();
      if (reached[k]) {
        eq["exact_seconds"] = *reached[k];
        eq["speedup"] = *reached[k] / hs;
      } else {  // not reached within --match-iter: a lower bound
        const double spent = exact_seconds + cont.value("seconds", 0.0);
        eq["exact_seconds_at_least"] = spent;
        eq["speedup_at_least"] = spent / hs;
      }
      h["equal_energy"] = eq;
    }
  }

  if (args.thread_scaling && !args.depths.empty()) {
    const nlohmann::json one = run("hierarchical", args.depths.back(), 1);
    out["thread_scaling"] = {{"depth", args.depths.back()},
                             {"one_thread_seconds", one["seconds"]},
                             {"speedup_1_to_2", one["seconds"].get<double>() /
                                                     out["hierarchical"].back()["seconds"].get<double>()}};
  }
  return out;
}

}  // namespace cvtmesh::bench
