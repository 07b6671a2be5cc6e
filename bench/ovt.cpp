// cvtmesh-bench ovt: the results of the OVT paper (Budninskiy et al. 2016)
// that cvtmesh reproduces, at the defaults of `cvtmesh run --energy ovt`.
// - Fig. 4: ||f - f_d||_L1 (= E_OVT) against N for g1, g2, g3 in the unit
//   cube decays as N^(-2/3) (eq. 21): the fitted log-log slope, at each N
//   as given (--no-refine).
// - Fig. 10: in the unit ball, f = a^2 x^2 + y^2 + z^2 gives cells whose
//   shape ratio (square root of the covariance's eigenvalue ratio) is a;
//   the median over the interior cells.
// - Timing: one Lloyd iteration with 30,000 sites (the paper: about 40 s).
#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "bench.hpp"
#include "cvtmesh/cvtmesh.hpp"
#include "cvtmesh/engine/builtin_domains.hpp"
#include "cvtmesh/engine/evaluation.hpp"
#include "cvtmesh/engine/ovt.hpp"
#include "cvtmesh/engine/parallel.hpp"
#include "cvtmesh/engine/sampling.hpp"

namespace cvtmesh::bench {

namespace fs = std::filesystem;

namespace {

// Least-squares slope of log y against log x.
double loglog_slope(const std::vector<double>& x, const std::vector<double>& y) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double a = std::log(x[k]), b = std::log(y[k]);
    sx += a, sy += b, sxx += a * a, sxy += a * b;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

nlohmann::json error_rates(const std::vector<int>& counts) {
  const Domain cube = make_box(Box{Vec3::Zero(), Vec3::Ones()});
  nlohmann::json out = nlohmann::json::object();
  for (const char* name : {"g1", "g2", "g3"}) {
    const ConvexFunction f = make_convex_function(name, cube);
    std::vector<double> n, error;
    nlohmann::json runs = nlohmann::json::array();
    for (int seeds : counts) {
      Options opt;
      opt.seeds = seeds;
      opt.quality_report = false;
      opt.ovt.refine = false;  // the error at the N given, as the figure plots it
      const Result r = mesh(cube, f, opt);
      n.push_back(seeds);
      error.push_back(r.report.energy);
      runs.push_back({{"seeds", seeds}, {"error_L1", r.report.energy}, {"status", to_string(r.report.status)},
                      {"iterations", r.report.iterations}, {"wall_seconds", r.report.wall_seconds},
                      {"valid", r.report.valid}});
    }
    const double slope = loglog_slope(n, error);
    out[name] = {{"runs", runs}, {"slope", slope}, {"expected_slope", -2.0 / 3.0},
                 {"within_10_percent", std::abs(slope + 2.0 / 3.0) <= 0.1 * 2.0 / 3.0}};
  }
  return out;
}

double median_interior_ratio(const Result& r) {
  std::vector<char> boundary(r.mesh.cell_count(), 0);
  for (int f = 0; f < r.mesh.face_count(); ++f)
    if (r.mesh.neighbour[f] < 0) boundary[r.mesh.owner[f]] = 1;
  const std::vector<double>* ratio = nullptr;
  for (const CellArray& a : r.cell_data)
    if (a.name == "shape_ratio") ratio = &a.value;
  std::vector<double> interior;
  for (int c = 0; c < r.mesh.cell_count(); ++c)
    if (!boundary[c]) interior.push_back((*ratio)[c]);
  return median(interior);
}

nlohmann::json aspect_ratios(int seeds) {
  const Domain ball = make_sphere();
  nlohmann::json out = nlohmann::json::array();
  for (double a : {2.0, 4.0, 10.0}) {
    const std::string name = "aspect:" + std::to_string(static_cast<int>(a));
    const ConvexFunction f = make_convex_function(name, ball);
    Options opt;
    opt.seeds = seeds;
    const Result r = mesh(ball, f, opt);
    const double m = median_interior_ratio(r);
    out.push_back({{"function", name}, {"a", a}, {"cells", r.report.cells}, {"median_interior_shape_ratio", m},
                   {"relative_error", std::abs(m - a) / a}, {"within_10_percent", std::abs(m - a) <= 0.1 * a},
                   {"status", to_string(r.report.status)}, {"wall_seconds", r.report.wall_seconds},
                   {"valid", r.report.valid}});
  }
  return out;
}

nlohmann::json lloyd_timing(int sites, int repeats) {
  const Domain cube = make_box(Box{Vec3::Zero(), Vec3::Ones()});
  const ConvexFunction f = make_convex_function("g1", cube);
  const OvtModel model(f);
  const std::vector<Vec3> seeds = sample_seeds(cube, model.size_field(), sites, 1);
  const Region region = Region::voi(cube);
  const auto lloyd = model.lloyd();
  const auto descent = model.at(2, Derivatives::Total);
  std::vector<double> lloyd_s, eval_s;
  for (int k = 0; k < repeats; ++k) {
    lloyd_s.push_back(seconds([&] { evaluate(region, *lloyd, seeds); }));
    eval_s.push_back(seconds([&] { evaluate(region, *descent, seeds); }));
  }
  return {{"sites", sites}, {"threads", ThreadLimit::active()}, {"lloyd_iteration_seconds", median(lloyd_s)},
          {"evaluation_seconds", median(eval_s)}, {"paper_seconds", 40}, {"goal_seconds", 1.0},
          {"repeats", repeats}};
}

}  // namespace

nlohmann::json ovt(const Args& args) {
  const fs::path dir = args.out_dir.empty() ? fs::current_path() : fs::path(args.out_dir);
  fs::create_directories(dir);
  const ThreadLimit limit(args.threads);
  std::vector<int> counts = {1000, 3000, 10000, 30000, 100000};
  if (args.seeds > 0) {  // another sweep: from 1,000 (or N/10) to N, by factors of about sqrt(10)
    const double first = std::min(1000.0, args.seeds / 10.0), steps = std::ceil(2 * std::log10(args.seeds / first));
    counts.clear();
    for (int k = 0; k <= steps; ++k)
      counts.push_back(std::max(1, static_cast<int>(std::lround(first * std::pow(args.seeds / first, k / steps)))));
  }
  nlohmann::json out = {{"benchmark", "ovt"}};
  out["timing"] = lloyd_timing(30000, args.repeats);
  out["fig10"] = aspect_ratios(3000);
  out["fig4"] = error_rates(counts);
  const fs::path json = dir / "ovt.json";
  std::ofstream(json) << out.dump(2) << "\n";
  const std::string command = "/usr/bin/python3 " + std::string(CVTMESH_BENCH_SCRIPTS) + "/ovt_plots.py " +
                              json.string() + " " + dir.string();
  out["pictures_command"] = command;
  out["pictures"] = std::system((command + " >/dev/null 2>&1").c_str()) == 0
                        ? "drawn in " + dir.string()
                        : "not drawn: needs python3-matplotlib (run the command above)";
  std::ofstream(json) << out.dump(2) << "\n";
  return out;
}

}  // namespace cvtmesh::bench
