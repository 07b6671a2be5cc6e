#include "timings.hpp"

#include "bench.hpp"
#include "cvtmesh/cvtmesh.hpp"
#include "cvtmesh/engine/energy.hpp"
#include "cvtmesh/engine/evaluation.hpp"
#include "cvtmesh/engine/parallel.hpp"
#include "cvtmesh/engine/rvd.hpp"

namespace cvtmesh::bench {

nlohmann::json evaluation_times(const Region& region, const Field& field, int p, const std::vector<Vec3>& seeds,
                                int repeats) {
  const LpEnergy energy(field, p, 1, Derivatives::Total);  // as the solver evaluates
  std::vector<double> eval, delaunay, clipping;
  for (int r = 0; r < repeats; ++r) {
    eval.push_back(seconds([&] { evaluate(region, energy, seeds); }));
    delaunay.push_back(seconds([&] { voronoi_diagram(seeds); }));
    const RestrictedDiagram rvd(region, seeds);
    clipping.push_back(seconds([&] {
      parallel_for(seeds.size(), [&](std::size_t k) {
        thread_local std::vector<ConvexCell> pieces;
        rvd.cell(rvd.visit(k), pieces);
      });
    }));
  }
  const double e = median(eval), d = median(delaunay), c = median(clipping);
  return {{"eval_seconds", e},
          {"evals_per_second", 1.0 / e},
          {"stages", {{"delaunay_seconds", d}, {"clipping_seconds", c}, {"integration_seconds", e - d - c}}}};
}

nlohmann::json default_run(const Domain& domain, const Field& field, int seeds, int p, int threads,
                           const std::string& name) {
  Options opt;
  opt.seeds = seeds;
  opt.threads = threads;
  opt.solver.p = p;
  Report report;
  const double wall = seconds([&] { report = mesh(domain, field, opt).report; });
  return {{name + "_seconds", wall},         {name + "_iterations", report.iterations},
          {name + "_evaluations", report.evaluations}, {name + "_status", to_string(report.status)},
          {"energy", report.energy},         {"valid", report.valid}};
}

}  // namespace cvtmesh::bench
