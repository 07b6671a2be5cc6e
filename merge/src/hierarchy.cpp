#include "cvtmesh/merge/hierarchy.hpp"

#include <chrono>
#include <functional>

#include "cvtmesh/engine/parallel.hpp"
#include "cvtmesh/engine/sampling.hpp"

namespace cvtmesh {

namespace {
double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

HierarchyResult optimise_hierarchy(const Box& box, const Field& field, int total_seeds,
                                   const HierarchyOptions& options) {
  options.merge.validate();
  HierarchyResult out;
  auto t0 = std::chrono::steady_clock::now();
  out.tree = split(box, field, total_seeds, options.split);
  out.report.split_seconds = since(t0);

  const int nodes = static_cast<int>(out.tree.node.size());
  std::vector<std::vector<Vec3>> seeds(nodes);  // each node's result, written by its own task
  std::vector<double> seconds(nodes, 0.0);
  std::vector<int> leaf_iterations(nodes, 0), leaf_evaluations(nodes, 0);
  std::vector<Termination> leaf_status(nodes, Termination::Converged);
  std::vector<MergeReport> merged(nodes);
  SolverOptions leaf_solver = options.solver;
  leaf_solver.on_iteration = nullptr;

  // Threshold recursion: both children as tasks, then the parent merges them.
  std::function<void(int)> solve = [&](int n) {
    const KdNode& nd = out.tree.node[n];
    if (nd.leaf()) {
      const auto start = std::chrono::steady_clock::now();
      std::vector<Vec3> start_seeds = sample_seeds(nd.box, field, nd.seeds, options.seed + n);
      if (leaf_solver.deadline && start >= *leaf_solver.deadline) {  // out of time: the leaf keeps its samples
        seeds[n] = std::move(start_seeds);
        leaf_status[n] = Termination::TimeLimit;
        return;
      }
      SolveResult r = optimise(std::move(start_seeds), Region::of_box(nd.box), field, leaf_solver);
      seeds[n] = std::move(r.seeds);
      leaf_iterations[n] = r.iterations;
      leaf_evaluations[n] = r.evaluations;
      leaf_status[n] = r.status;
      seconds[n] = since(start);
      return;
    }
    parallel_invoke([&] { solve(nd.child[0]); }, [&] { solve(nd.child[1]); });
    const auto start = std::chrono::steady_clock::now();
    std::vector<Vec3>& s = seeds[n];
    for (int c : nd.child) {
      s.insert(s.end(), seeds[c].begin(), seeds[c].end());
      std::vector<Vec3>().swap(seeds[c]);
    }
    merged[n] = merge_children(nd.box, nd.axis, nd.cut, field, s, options.solver, options.merge);
    seconds[n] = since(start);
  };
  t0 = std::chrono::steady_clock::now();
  solve(0);
  out.report.optimise_wall_seconds = since(t0);
  out.seeds = std::move(seeds[0]);
  for (int n = 0; n < nodes; ++n) {
    const Termination status = out.tree.node[n].leaf() ? leaf_status[n] : merged[n].status;
    if (out.report.status == Termination::Converged) out.report.status = status;
    if (out.tree.node[n].leaf()) {
      ++out.report.leaves;
      out.report.leaves_seconds += seconds[n];
      out.report.leaf_iterations += leaf_iterations[n];
      out.report.leaf_evaluations += leaf_evaluations[n];
    } else {
      ++out.report.merges;
      out.report.merges_seconds += seconds[n];
      out.report.junction_seeds += merged[n].junction_seeds;
      out.report.merge_iterations += merged[n].iterations;
      out.report.merge_evaluations += merged[n].evaluations;
    }
  }
  out.report.merge = std::move(merged);
  out.report.leaf_status = std::move(leaf_status);
  return out;
}

}  // namespace cvtmesh
