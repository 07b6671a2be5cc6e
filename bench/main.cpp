// cvtmesh-bench: benchmarks printed as one JSON object each (Release builds).
#include <CLI/CLI.hpp>
#include <iostream>

#include "bench.hpp"

int main(int argc, char** argv) {
  CLI::App app{"cvtmesh-bench: performance of cvtmesh, as JSON on stdout"};
  cvtmesh::bench::Args args;
  app.require_subcommand(1);
  CLI::App* core = app.add_subcommand("core", "exact method on test5-constant: evaluation and solve times");
  for (CLI::App* sub : {core}) {
    sub->add_option("--seeds", args.seeds, "number of seeds (default: the benchmark's)");
    sub->add_option("--p", args.p, "the power p (default: the benchmark's)");
    sub->add_option("--threads", args.threads, "threads (default: the benchmark's)");
    sub->add_option("--repeats", args.repeats, "timed repetitions, the median is reported")->capture_default_str();
  }
  CLI11_PARSE(app, argc, argv);
  if (args.repeats < 1) {
    std::cerr << "cvtmesh-bench: error: --repeats must be >= 1\n";
    return 2;
  }
  std::cout << cvtmesh::bench::core(args).dump(2) << std::endl;
  return 0;
}
