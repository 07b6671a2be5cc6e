// cvtmesh-bench: benchmarks printed as one JSON object each (Release builds).
#include <CLI/CLI.hpp>
#include <iostream>

#include "bench.hpp"

int main(int argc, char** argv) {
  CLI::App app{"cvtmesh-bench: performance of cvtmesh, as JSON on stdout"};
  cvtmesh::bench::Args args;
  app.require_subcommand(1);
  CLI::App* core = app.add_subcommand("core", "exact method on test5-constant: evaluation and solve times");
  CLI::App* iso = app.add_subcommand("iso", "exact method, isotropic p = 2 in the unit box: evaluation and default run");
  core->add_option("--field", args.field, "the built-in field on cube20 (periodic: BD's)")->capture_default_str();
  for (CLI::App* sub : {core, iso}) sub->add_flag("!--no-run", args.run, "time evaluations only, not the default run");
  CLI::App* tables12 =
      app.add_subcommand("tables12", "Fig. 5-6 / Tables I-II: one cut in a flat box, before/after/exact beside the paper's");
  tables12->alias("flatbox");
  CLI::App* depths = app.add_subcommand("depths", "exact vs hierarchical at depths 1/4/8 on a case, ratios in one run");
  depths->add_option("--case", args.case_name, "a cvtmesh --case preset (default BD)");
  depths->add_option("--depths", args.depths, "depths to compare")->capture_default_str();
  depths->add_flag("!--no-thread-scaling", args.thread_scaling, "skip the 1-thread run");
  depths->add_option("--match-iter", args.match_iter,
                     "at equal energy: continue the exact method's last stage for at most this many iterations (0: skip)")
      ->capture_default_str();
  depths->add_option("--hier-max-iter", args.hier_max_iter, "the hierarchical runs' --max-iter (default: cvtmesh's)");
  depths->add_option("--hier-lloyd-iter", args.hier_lloyd_iter, "the hierarchical runs' --lloyd-iter");
  depths->add_option("--hier-merge-iter", args.hier_merge_iter, "the hierarchical runs' --merge-iter");
  depths->add_option("--leaf-seeds", args.leaf_seeds, "the hierarchical runs' --leaf-seeds (default: cvtmesh's)");
  CLI::App* table3 = app.add_subcommand("table3", "Table III: TR, TC, BD at N = 100,000; LL, exact, H8; ratios and pictures");
  CLI::App* table4 = app.add_subcommand("table4", "Table IV: cube20, radial/constant/periodic, N = 10,000; LL, H1, H4");
  CLI::App* quick = app.add_subcommand("quick", "table3, table4, tables12 and depths at small sizes, one run each");
  CLI::App* ovt = app.add_subcommand(
      "ovt", "the OVT paper: error rate N^(-2/3) (Fig. 4), cell aspect in a ball (Fig. 10), a Lloyd iteration at 30,000 sites");
  ovt->add_option("--seeds", args.seeds, "Fig. 4 sweeps N from 1,000 up to this (default 100,000)");
  ovt->add_option("--threads", args.threads, "threads (default: all cores)");
  ovt->add_option("--repeats", args.repeats, "timed repetitions of the Lloyd iteration, the median is reported")
      ->capture_default_str();
  ovt->add_option("--out-dir", args.out_dir, "where the JSON and the pictures go (default: .)");
  CLI::App* scaling = app.add_subcommand(
      "scaling", "the hierarchical method's time and memory from 10,000 to 1,000,000 seeds, fitted as N^k");
  scaling->add_option("--sizes", args.sizes, "seed counts")->capture_default_str();
  scaling->add_option("--threads", args.threads, "threads (default 2)");
  scaling->add_option("--out-dir", args.out_dir, "where the JSON, the reports and scaling.png go (default: .)");
  scaling->add_flag("--keep-meshes", args.keep_meshes, "keep each size's VTU (by default each is deleted once measured)");
  for (CLI::App* sub : {table3, table4, quick}) {
    sub->add_option("--seeds", args.seeds, "number of seeds (default: the table's)");
    sub->add_option("--threads", args.threads, "threads (default 2)");
  }
  for (CLI::App* sub : {table3, table4, tables12, depths, quick})
    sub->add_option("--out-dir", args.out_dir, "where the JSON, the meshes and the pictures go (default: .)");
  for (CLI::App* sub : {table3, table4})
    sub->add_option("--repeats", args.table_repeats, "runs per measurement, the median is reported")->capture_default_str();
  for (CLI::App* sub : {core, iso, tables12, depths}) {
    sub->add_option("--seeds", args.seeds, "number of seeds (default: the benchmark's)");
    sub->add_option("--p", args.p, "the power p (default: the benchmark's)");
    sub->add_option("--threads", args.threads, "threads (default: the benchmark's)");
  }
  for (CLI::App* sub : {core, iso, depths})
    sub->add_option("--repeats", args.repeats, "timed repetitions, the median is reported")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  if (args.match_iter < 0 || args.hier_max_iter < -1 || args.hier_lloyd_iter < -1 || args.hier_merge_iter < -1 ||
      args.leaf_seeds < 0) {
    std::cerr << "cvtmesh-bench: error: iteration counts must be >= 0\n";
    return 2;
  }
  if (args.repeats < 1 || args.table_repeats < 1) {
    std::cerr << "cvtmesh-bench: error: --repeats must be >= 1\n";
    return 2;
  }
  try {
    const nlohmann::json out = *core     ? cvtmesh::bench::core(args)
                               : *iso    ? cvtmesh::bench::iso(args)
                               : *ovt    ? cvtmesh::bench::ovt(args)
                               : *scaling ? cvtmesh::bench::scaling(args)
                                          : cvtmesh::bench::suite(app.get_subcommands().front()->get_name(), args);
    std::cout << out.dump(2) << std::endl;
  } catch (const std::exception& e) {
    std::cerr << "cvtmesh-bench: error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
