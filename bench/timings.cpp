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
  auto all_cells = [&](const RestrictedDiagram& rvd) {
    parallel_for(seeds.size(), [&](std::size_t k) {
      thread_local std::vector<ConvexCell> pieces;
      rvd.cell(rvd.visit(k), pieces);
    });
  };
  std::vector<double> eval, cells, exact_eval, delaunay, clipping;
  int fallbacks = 0;
  for (int r = 0; r < repeats; ++r) {
    eval.push_back(seconds([&] { fallbacks = evaluate(region, energy, seeds).fallback_cells; }));
    cells.push_back(seconds([&] { all_cells(RestrictedDiagram(region, seeds, FromNearestSeeds{})); }));
    exact_eval.push_back(seconds([&] { evaluate(region, energy, seeds, CellSource::Triangulation); }));
    delaunay.push_back(seconds([&] { voronoi_diagram(seeds); }));
    const RestrictedDiagram rvd(region, seeds);
    clipping.push_back(seconds([&] { all_cells(rvd); }));
  }
  const double e = median(eval), c = median(cells), x = median(exact_eval), d = median(delaunay),
               k = median(clipping);
  return {{"eval_seconds", e},
          {"evals_per_second", 1.0 / e},
          {"stages", {{"cells_seconds", c}, {"integration_seconds", e - c}}},
          {"cells_cut_as_convex_cells", fallbacks},
          {"triangulation_eval_seconds", x},
          {"triangulation_stages",
           {{"delaunay_seconds", d}, {"cells_seconds", k}, {"integration_seconds", x - d - k}}},
          {"eval_over_triangulation_eval", e / x}};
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
