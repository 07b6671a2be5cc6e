// cvtmesh-bench depths: the exact method against the hierarchical one at
// depths 1, 4 and 8 on one case, in one run: times, energies and their ratios,
// and the hierarchical speed-up from 1 to 2 threads at the deepest depth.
#include "bench.hpp"
#include "cvtmesh/cvtmesh.hpp"
#include "cases.hpp"

namespace cvtmesh::bench {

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

  auto run = [&](const std::string& method, int depth, int threads) {
    Options o = opt;
    o.method = method;
    o.depth = depth;
    o.threads = threads;
    Report r;
    const double s = seconds([&] { r = mesh(domain, field, o).report; });
    nlohmann::json j = {{"method", method}, {"threads", threads}, {"seconds", s}, {"energy", r.energy},
                        {"cells", r.cells}, {"valid", r.valid}, {"shape_ratio_mean", r.shape_ratio.mean},
                        {"grad_norm_mean", r.grad_norm.mean}};
    if (method == "hierarchical") {
      j["depth"] = depth;
      j["leaves"] = r.leaves;
      j["junction_seeds"] = r.junction_seeds;
      for (const auto& [stage, sec] : r.stage_seconds) j["stage_seconds"][stage] = sec;
    }
    return j;
  };
  nlohmann::json out = {{"benchmark", "depths"}, {"case", c.name}, {"seeds", n}, {"p", p}};
  const nlohmann::json exact = run("exact", 0, opt.threads);
  out["exact"] = exact;
  for (int depth : args.depths) {
    nlohmann::json h = run("hierarchical", depth, opt.threads);
    h["speedup_vs_exact"] = exact["seconds"].get<double>() / h["seconds"].get<double>();
    h["energy_ratio_vs_exact"] = h["energy"].get<double>() / exact["energy"].get<double>();
    out["hierarchical"].push_back(h);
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
