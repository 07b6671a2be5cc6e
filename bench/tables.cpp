// cvtmesh-bench table3 | table4 | tables12 | depths | quick: the paper's
// comparisons (Tables I-IV, sections V-D and V-E), every method at its
// defaults, in one run, saved as DIR/SUITE.json beside its pictures.
//
// Tables III and IV: each measurement is a `cvtmesh run` in a process of its own, so that its
// wall and CPU seconds and its peak RSS (wait4's rusage) are its own; its
// report gives iterations, evaluations, energy, statistics and status. The
// final seeds of every method are then evaluated by `cvtmesh energy` in the
// continuous Lp-CVT energy, by cubature, the one common measure (the Levy-Liu
// method minimises its own piecewise constant energy, and a field sampled once
// per tetrahedron gives an energy near, not equal to, the continuous one).
//
// At equal energy: E* is the lowest continuous energy among the methods; a
// method's time is when it first came within 0.5% of E*: from its history for
// the methods that optimise in the VOI (each history scaled by the ratio of
// the method's final continuous to its own energy), its whole time for the
// hierarchical one if its result is within the bound, none otherwise.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <thread>

#include "bench.hpp"
#include "cases.hpp"
#include "process.hpp"

namespace cvtmesh::bench {

namespace {

namespace fs = std::filesystem;

constexpr double kEqualEnergy = 0.005;

struct Runner {
  std::string label;       // as the tables name it: LL, exact, H1, H4, H8
  std::string method;      // cvtmesh --method
  int depth = 0;           // hierarchical only
};

struct Suite {
  std::string name;
  std::vector<std::string> cases;
  int seeds;
  std::vector<Runner> runners;
  std::vector<std::pair<std::string, std::string>> ratios;  // T_a / T_b
  nlohmann::json paper;    // the paper's ratios, by case then "a/b"
};

nlohmann::json stats(const nlohmann::json& s) { return {{"mean", s["mean"]}, {"std", s["std"]}, {"max", s["max"]}}; }

// One case, one method: `repeats` runs, medians of their times.
nlohmann::json measure(const cli::Case& c, int seeds, const Runner& r, int repeats, int threads, const fs::path& dir) {
  const std::string stem = c.name + "_" + r.label;
  const fs::path mesh = dir / (stem + ".vtu"), report = dir / (stem + ".json"), points = dir / (stem + ".xyz");
  std::vector<std::string> argv = {cvtmesh_program(), "run", "--domain", c.domain, "--field", c.field,
                                   "--p", std::to_string(c.p), "--seeds", std::to_string(seeds),
                                   "--method", r.method, "--threads", std::to_string(threads), "--quiet",
                                   "--out", mesh.string(), "--report", report.string(), "--seeds-out", points.string()};
  if (r.method == "hierarchical") argv.insert(argv.end(), {"--depth", std::to_string(r.depth)});
  std::vector<double> wall, cpu, rss;
  for (int k = 0; k < repeats; ++k) {
    const Process p = spawn(argv, dir / (stem + ".out"));
    wall.push_back(p.wall);
    cpu.push_back(p.cpu);
    rss.push_back(p.peak_rss_mib);
  }
  nlohmann::json rep;
  std::ifstream(report) >> rep;
  // The continuous Lp-CVT energy of the final seeds, whatever the method minimised
  // (by cubature, whatever sampling the run used).
  const Process e = spawn({cvtmesh_program(), "energy", "--domain", c.domain, "--field", c.field, "--p",
                           std::to_string(c.p), "--field-sampling", "cubature", "--threads", std::to_string(threads),
                           "--seeds-in", points.string()},
                          dir / (stem + ".energy"));
  const double energy_lp = std::stod(e.out.substr(e.out.rfind(' ') + 1));
  nlohmann::json j = {{"method", r.method},
                      {"wall_seconds", median(wall)},
                      {"wall_seconds_runs", wall},
                      {"cpu_seconds", median(cpu)},
                      {"peak_rss_mib", median(rss)},
                      {"iterations", rep["iterations"]},
                      {"evaluations", rep["evaluations"]},
                      {"energy", rep["energy"]},
                      {"energy_lp", energy_lp},
                      {"cells", rep["cells"]},
                      {"valid", rep["valid"]},
                      {"status", rep["status"]},
                      {"grad_norm", stats(rep["grad_norm"])},
                      {"shape_ratio", stats(rep["shape_ratio"])},
                      {"mesh", mesh.string()},
                      {"report", report.string()}};
  if (r.method == "hierarchical") j["depth"] = r.depth;
  return j;
}

// When the run first came within the bound of `target` (continuous energy), or nothing.
std::optional<double> seconds_to(const nlohmann::json& m, double target) {
  if (m["method"] == "hierarchical")
    return m["energy_lp"].get<double>() <= target ? std::optional<double>(m["wall_seconds"].get<double>())
                                                  : std::nullopt;
  nlohmann::json rep;
  std::ifstream(m["report"].get<std::string>()) >> rep;
  const nlohmann::json& h = rep["history"];
  if (h.empty()) return std::nullopt;
  const double scale = m["energy_lp"].get<double>() / m["energy"].get<double>();
  const double outside = m["wall_seconds"].get<double>() - h.back()["seconds"].get<double>();  // sampling, mesh
  for (const nlohmann::json& r : h)
    if (r["stage"] == "descent" && r["p"] == rep["p"] && r["energy"].get<double>() * scale <= target)
      return outside + r["seconds"].get<double>();
  return std::nullopt;
}

nlohmann::json run_suite(const Suite& s, const Args& args, const fs::path& dir) {
  const int seeds = args.seeds > 0 ? args.seeds : s.seeds;
  const int repeats = args.table_repeats;
  const int threads = args.threads > 0 ? args.threads : 2;
  nlohmann::json out = {{"benchmark", s.name}, {"seeds", seeds}, {"repeats", repeats}, {"threads", threads},
                        {"hardware_threads", std::thread::hardware_concurrency()}, {"paper", s.paper}};
  for (const std::string& name : s.cases) {
    const cli::Case& c = cli::find_case(name);
    nlohmann::json cj = {{"case", c.name}, {"domain", c.domain}, {"field", c.field}, {"p", c.p}};
    double best = HUGE_VAL;
    for (const Runner& r : s.runners) {
      cj["methods"][r.label] = measure(c, seeds, r, repeats, threads, dir);
      best = std::min(best, cj["methods"][r.label]["energy_lp"].get<double>());
    }
    const double target = (1 + kEqualEnergy) * best;
    cj["equal_energy"]["target_energy_lp"] = target;
    for (const Runner& r : s.runners) {
      const auto t = seconds_to(cj["methods"][r.label], target);
      cj["equal_energy"]["seconds"][r.label] = t ? nlohmann::json(*t) : nlohmann::json(nullptr);
    }
    for (const auto& [a, b] : s.ratios) {
      const std::string key = "T_" + a + "/T_" + b;
      cj["ratios"][key] = cj["methods"][a]["wall_seconds"].get<double>() / cj["methods"][b]["wall_seconds"].get<double>();
      const nlohmann::json& ta = cj["equal_energy"]["seconds"][a];
      const nlohmann::json& tb = cj["equal_energy"]["seconds"][b];
      cj["equal_energy"]["ratios"][key] =
          ta.is_null() || tb.is_null() ? nlohmann::json(nullptr) : nlohmann::json(ta.get<double>() / tb.get<double>());
    }
    out["cases"].push_back(cj);
  }
  return out;
}

Suite table3() {
  return {"table3",
          {"TR", "TC", "BD"},
          100000,
          {{"LL", "levy-liu", 0}, {"exact", "exact", 0}, {"H8", "hierarchical", 8}},
          {{"exact", "LL"}, {"H8", "exact"}, {"H8", "LL"}},
          {{"TR", {{"T_exact/T_LL", 1.84}, {"T_H8/T_exact", 0.75}, {"T_H8/T_LL", 1.38}}},
           {"TC", {{"T_exact/T_LL", 2.03}, {"T_H8/T_exact", 0.26}, {"T_H8/T_LL", 0.52}}},
           {"BD", {{"T_exact/T_LL", 0.4}, {"T_H8/T_exact", 0.26}, {"T_H8/T_LL", 0.1}}}}};
}

Suite table4() {
  return {"table4",
          {"test5-radial", "test5-constant", "test5-periodic"},
          10000,
          {{"LL", "levy-liu", 0}, {"H1", "hierarchical", 1}, {"H4", "hierarchical", 4}},
          {{"H1", "LL"}, {"H4", "H1"}, {"H4", "LL"}},
          {{"test5-radial", {{"T_H1/T_LL", 0.39}, {"T_H4/T_H1", 0.2}, {"T_H4/T_LL", 0.08}}},
           {"test5-constant", {{"T_H1/T_LL", 0.22}, {"T_H4/T_H1", 0.43}, {"T_H4/T_LL", 0.1}}},
           {"test5-periodic", {{"T_H1/T_LL", 0.014}, {"T_H4/T_H1", 0.15}, {"T_H4/T_LL", 2.2e-3}}}}};
}

// The pictures beside the JSON (bench/plots.py: matplotlib and VTK's Python).
void plot(const fs::path& json, const fs::path& dir, nlohmann::json& out) {
  const std::string script = std::string(CVTMESH_BENCH_SCRIPTS) + "/plots.py";
  const std::string command = "/usr/bin/python3 " + script + " " + json.string() + " " + dir.string();
  out["pictures_command"] = command;
  if (std::system((command + " >/dev/null 2>&1").c_str()) != 0)
    out["pictures"] = "not drawn: needs python3-matplotlib and python3-vtk9 (run the command above)";
  else
    out["pictures"] = "drawn in " + dir.string();
}

// Saves the suite's JSON (and draws its pictures: depths has none).
nlohmann::json finish(const std::string& name, nlohmann::json out, const fs::path& dir) {
  const fs::path json = dir / (name + ".json");
  std::ofstream(json) << out.dump(2) << "\n";
  if (name == "depths") return out;
  plot(json, dir, out);
  std::ofstream(json) << out.dump(2) << "\n";
  return out;
}

}  // namespace

nlohmann::json suite(const std::string& name, const Args& args) {
  const fs::path dir = args.out_dir.empty() ? fs::current_path() : fs::path(args.out_dir);
  fs::create_directories(dir);
  if (name == "table3") return finish("table3", run_suite(table3(), args, dir), dir);
  if (name == "table4") return finish("table4", run_suite(table4(), args, dir), dir);
  if (name == "tables12") return finish("tables12", tables12(args), dir);
  if (name == "depths") return finish("depths", depths(args), dir);
  // quick: every suite at a size that runs in minutes, one run each.
  Args small = args;
  small.table_repeats = 1;
  nlohmann::json out = {{"benchmark", "quick"}};
  small.seeds = args.seeds > 0 ? args.seeds : 300;
  out["table3"] = run_suite(table3(), small, dir);
  out["table4"] = run_suite(table4(), small, dir);
  small.seeds = args.seeds > 0 ? args.seeds : 400;
  out["tables12"] = tables12(small);
  // BD with leaves small enough that depths 1, 4 and 8 are three trees.
  small.seeds = args.seeds > 0 ? args.seeds : 1000;
  small.leaf_seeds = 50;
  small.match_iter = 0;
  small.thread_scaling = false;
  out["depths"] = depths(small);
  return finish("quick", out, dir);
}

}  // namespace cvtmesh::bench
