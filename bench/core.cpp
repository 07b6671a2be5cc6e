// cvtmesh-bench core: where the exact method's time goes on test5-constant
// (cube20, constant anisotropy), N = 10,000 seeds, p = 4, 2 threads; with
// --field, another built-in field on the same cube (periodic: BD's, by cubature).
#include "bench.hpp"
#include "timings.hpp"

#include <chrono>

#include "cvtmesh/cvtmesh.hpp"
#include "cvtmesh/engine/builtin_domains.hpp"
#include "cvtmesh/engine/parallel.hpp"
#include "cvtmesh/engine/sampling.hpp"

namespace cvtmesh::bench {

nlohmann::json core(const Args& args) {
  const int n = args.seeds > 0 ? args.seeds : 10000;
  const int p = args.p > 0 ? args.p : 4;
  const int threads = args.threads > 0 ? args.threads : 2;
  const ThreadLimit limit(threads);
  const Domain cube = make_cube_grid(20);
  const Field field = make_field(args.field, cube);
  const Region region = Region::voi(cube);

  // A realistic configuration: the seeds after Lloyd, as the descent sees them.
  SolverOptions lloyd_only;
  lloyd_only.p = 2;
  lloyd_only.lloyd_iterations = 10;
  lloyd_only.max_iterations = 0;
  const std::vector<Vec3> seeds = optimise(sample_seeds(cube, field, n, 1), region, field, lloyd_only).seeds;

  nlohmann::json out = evaluation_times(region, field, p, seeds, args.repeats);
  out.update(nlohmann::json{
      {"benchmark", "core"}, {"case", args.field == "constant" ? "test5-constant" : "cube20-" + args.field}, {"seeds", n}, {"p", p}, {"threads", threads},
      {"repeats", args.repeats}, {"targets", {{"eval_seconds", 0.12}}}});
  if (!args.run) return out;
  out.update(default_run(cube, field, n, p, threads, "solve"));
  return out;
}

}  // namespace cvtmesh::bench
