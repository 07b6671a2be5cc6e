// cvtmesh-bench iso: the isotropic reference case of geogram's volumetric CVT
// (unit box, p = 2, N = 100,000 seeds, 2 threads): evaluation time by stage and
// the default run's wall time and normalised second moment G = E N^(2/3) / 3.
#include "bench.hpp"
#include "timings.hpp"

#include <cmath>

#include "cvtmesh/cvtmesh.hpp"
#include "cvtmesh/engine/builtin_domains.hpp"
#include "cvtmesh/engine/parallel.hpp"
#include "cvtmesh/engine/sampling.hpp"

namespace cvtmesh::bench {

nlohmann::json iso(const Args& args) {
  const int n = args.seeds > 0 ? args.seeds : 100000;
  const int p = args.p > 0 ? args.p : 2;
  const int threads = args.threads > 0 ? args.threads : 2;
  const ThreadLimit limit(threads);
  const Domain box = make_box(Box{Vec3(0, 0, 0), Vec3(1, 1, 1)});
  const Field field = make_field("iso", box);
  const Region region = Region::voi(box);
  const std::vector<Vec3> seeds = sample_seeds(box, field, n, 1);

  nlohmann::json out = evaluation_times(region, field, p, seeds, args.repeats);
  out.update(nlohmann::json{
      {"benchmark", "iso"}, {"case", "unit box, iso"}, {"seeds", n}, {"p", p}, {"threads", threads},
      {"repeats", args.repeats}, {"targets", {{"eval_seconds", 0.4}, {"run_seconds", 20.0}, {"G", 0.0797}}}});
  if (!args.run) return out;
  out.update(default_run(box, field, n, p, threads, "run"));
  // Normalised second moment of the unit box's cells: E N^(2/3) / 3 for p = 2.
  out["G"] = out["energy"].get<double>() * std::pow(static_cast<double>(n), 2.0 / 3.0) / 3.0;
  return out;
}

}  // namespace cvtmesh::bench
