// cvtmesh-bench scaling: how the hierarchical method's time and memory grow
// with N, at its defaults, on the convergence issue's case (the unit box,
// constant anisotropy, p = 4, the binary VTU written). Each size is a
// `cvtmesh run` in a process of its own (wall, CPU, peak RSS from wait4).
// Time and memory are fitted as c N^k over the sizes (least squares in
// log-log); each pair of consecutive sizes also gives its own exponent, and
// the last one, the growth at the largest sizes, extrapolates to 10,000,000
// seeds. scaling.png plots both.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "bench.hpp"
#include "process.hpp"

namespace cvtmesh::bench {

namespace {

namespace fs = std::filesystem;

// Least squares of log y = log c + k log N: {k, c}.
std::pair<double, double> power_fit(const std::vector<double>& n, const std::vector<double>& y) {
  const double m = static_cast<double>(n.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const double x = std::log(n[i]), v = std::log(y[i]);
    sx += x, sy += v, sxx += x * x, sxy += x * v;
  }
  const double k = (m * sxy - sx * sy) / (m * sxx - sx * sx);
  return {k, std::exp((sy - k * sx) / m)};
}

nlohmann::json fit_json(const std::vector<double>& n, const std::vector<double>& y, double at) {
  const auto [k, c] = power_fit(n, y);
  std::vector<double> local;
  for (std::size_t i = 1; i < n.size(); ++i) local.push_back(std::log(y[i] / y[i - 1]) / std::log(n[i] / n[i - 1]));
  return {{"exponent", k},
          {"coefficient", c},
          {"local_exponents", local},
          {"at_10000000", y.back() * std::pow(at / n.back(), local.back())}};
}

}  // namespace

nlohmann::json scaling(const Args& args) {
  const fs::path dir = args.out_dir.empty() ? fs::current_path() : fs::path(args.out_dir);
  fs::create_directories(dir);
  std::vector<int> sizes = args.sizes;
  std::sort(sizes.begin(), sizes.end());
  sizes.erase(std::unique(sizes.begin(), sizes.end()), sizes.end());
  if (sizes.size() < 2) throw std::invalid_argument("scaling needs at least two different sizes");
  if (sizes.front() < 1) throw std::invalid_argument("sizes must be positive");
  const int threads = args.threads > 0 ? args.threads : 2;
  nlohmann::json out = {{"benchmark", "scaling"},
                        {"case", "box, constant field, p = 4, hierarchical method at its defaults"},
                        {"threads", threads}};
  const fs::path json = dir / "scaling.json";
  std::vector<double> n, wall, rss;
  for (int seeds : sizes) {
    const std::string stem = "scaling_" + std::to_string(seeds);
    const fs::path mesh = dir / (stem + ".vtu"), report = dir / (stem + ".json");
    const Process p = spawn({cvtmesh_program(), "run", "--domain", "box", "--field", "constant", "--p", "4",
                             "--seeds", std::to_string(seeds), "--method", "hierarchical", "--threads",
                             std::to_string(threads), "--quiet", "--out", mesh.string(), "--report", report.string()},
                            dir / (stem + ".out"));
    nlohmann::json rep;
    std::ifstream(report) >> rep;
    out["runs"].push_back({{"seeds", seeds},
                           {"wall_seconds", p.wall},
                           {"cpu_seconds", p.cpu},
                           {"peak_rss_mib", p.peak_rss_mib},
                           {"kib_per_seed", p.peak_rss_mib * 1024 / seeds},
                           {"mesh_bytes", fs::file_size(mesh)},
                           {"status", rep["status"]},
                           {"valid", rep["valid"]},
                           {"cells", rep["cells"]},
                           {"energy", rep["energy"]},
                           {"leaves", rep["leaves"]},
                           {"merges", rep["merges"]},
                           {"leaf_status", rep["leaf_status"]},
                           {"merge_status", rep["merge_status"]},
                           {"junction_seeds", rep["junction_seeds"]},
                           {"stage_seconds", rep["stage_seconds"]},
                           {"report", report.string()}});
    if (!args.keep_meshes) fs::remove(mesh);
    n.push_back(seeds);
    wall.push_back(p.wall);
    rss.push_back(p.peak_rss_mib);
    if (n.size() >= 2)
      out["fit"] = {{"wall_seconds", fit_json(n, wall, 1e7)}, {"peak_rss_mib", fit_json(n, rss, 1e7)}};
    std::ofstream(json) << out.dump(2) << "\n";  // after each size: a suite stopped early keeps what it measured
  }
  const std::string command = "/usr/bin/python3 " + std::string(CVTMESH_BENCH_SCRIPTS) + "/scaling_plot.py " +
                              json.string() + " " + (dir / "scaling.png").string();
  out["pictures_command"] = command;
  out["pictures"] = std::system((command + " >/dev/null 2>&1").c_str()) == 0
                        ? "drawn in " + (dir / "scaling.png").string()
                        : "not drawn: needs python3-matplotlib (run the command above)";
  std::ofstream(json) << out.dump(2) << "\n";
  return out;
}

}  // namespace cvtmesh::bench
