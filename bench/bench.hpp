// Shared helpers of the benchmark harness: timing, medians, arguments.
#pragma once
#include <algorithm>
#include <chrono>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace cvtmesh::bench {

struct Args {
  int seeds = 0;    ///< 0: the benchmark's default
  int p = 0;        ///< 0: the benchmark's default
  int threads = 0;  ///< 0: the benchmark's default
  int repeats = 5;
  std::string case_name;           ///< depths: a --case preset (default BD)
  std::string field = "constant";  ///< core: the built-in field on cube20
  std::vector<int> depths = {1, 4, 8};
  bool thread_scaling = true;
  bool run = true;  ///< core, iso: also time the default run
  int match_iter = 100;       ///< depths: most iterations to continue the exact method at equal energy (0: skip)
  int hier_max_iter = -1;     ///< depths: the hierarchical method's --max-iter (-1: the default)
  int hier_lloyd_iter = -1;   ///< depths: its --lloyd-iter
  int hier_merge_iter = -1;   ///< depths: its --merge-iter
  int leaf_seeds = 0;         ///< depths: the hierarchical method's --leaf-seeds (0: the default)
  int table_repeats = 3;      ///< table3, table4: runs per measurement, the median is reported
  std::string out_dir;        ///< the suites, ovt, scaling: where the JSON, meshes and pictures go (default: .)
  std::vector<int> sizes = {10000, 30000, 100000, 300000, 1000000};  ///< scaling: the seed counts
  bool keep_meshes = false;   ///< scaling: keep each size's VTU
};

template <class F>
double seconds(F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

nlohmann::json core(const Args& args);
nlohmann::json iso(const Args& args);
/// Fig. 5-6 and Tables I-II on the flat box (tables12.cpp).
nlohmann::json tables12(const Args& args);
nlohmann::json depths(const Args& args);
/// table3, table4, tables12, depths or quick, saved as DIR/SUITE.json with its
/// pictures (tables.cpp); Tables III and IV run each measurement in a process of its own.
nlohmann::json suite(const std::string& name, const Args& args);
/// The hierarchical method's time and memory against N, fitted and extrapolated (scaling.cpp).
nlohmann::json scaling(const Args& args);
/// The OVT paper's Fig. 4 and 10 and its timing (ovt.cpp).
nlohmann::json ovt(const Args& args);

}  // namespace cvtmesh::bench
