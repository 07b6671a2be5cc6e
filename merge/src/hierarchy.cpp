#include "cvtmesh/merge/hierarchy.hpp"

#include <atomic>
#include <chrono>
#include <functional>
#include <mutex>

#include "cvtmesh/engine/parallel.hpp"
#include "cvtmesh/engine/sampling.hpp"

namespace cvtmesh {

namespace {
double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

HierarchyResult optimise_hierarchy(const Box& box, const Field& field, const EnergyModel& energy, int total_seeds,
                                   const HierarchyOptions& options) {
  options.merge.validate();
  energy.check(Region::of_box(box));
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
  std::vector<char> outside(nodes, 0);
  auto reaches_voi = [&](const KdNode& nd, const Box& part) { return !options.reaches_voi || options.reaches_voi(nd, part); };
  // A stop asked by the progress callback reaches running solves through
  // their iteration callback, and the tasks not started yet directly.
  std::atomic<bool> stop{false};
  SolverOptions task_solver = options.solver;  // of the leaves and the merges
  task_solver.on_iteration = [&stop](const IterationRecord&) { return !stop.load(); };
  MergeOptions concatenate = options.merge;
  concatenate.reoptimise = false;

  HierarchyProgress progress;
  double leaf_seeds_done = 0, merge_seeds_done = 0, leaf_seeds_left = 0, merge_seeds_left = 0;
  double leaf_work = 0, merge_work = 0;  // task seconds spent on leaves and on merges
  for (const KdNode& nd : out.tree.node) {
    (nd.leaf() ? progress.leaves : progress.merges) += 1;
    (nd.leaf() ? leaf_seeds_left : merge_seeds_left) += nd.seeds;
  }
  std::mutex progress_mutex;
  const auto run_start = std::chrono::steady_clock::now();
  auto report_progress = [&](bool leaf, int node_seeds, double task_seconds, double energy) {
    if (!options.on_progress) return;
    const std::lock_guard<std::mutex> lock(progress_mutex);
    (leaf ? progress.leaves_done : progress.merges_done) += 1;
    (leaf ? leaf_seeds_done : merge_seeds_done) += node_seeds;
    (leaf ? leaf_seeds_left : merge_seeds_left) -= node_seeds;
    (leaf ? leaf_work : merge_work) += task_seconds;
    progress.finished = leaf ? "leaf" : "merge";
    progress.energy = energy;
    progress.seconds = since(run_start);
    if (leaf_seeds_done > 0) {
      const double leaf_pace = leaf_work / leaf_seeds_done;
      const double merge_pace = merge_seeds_done > 0 ? merge_work / merge_seeds_done : 0.2 * leaf_pace;
      const double work_left = leaf_pace * leaf_seeds_left + merge_pace * merge_seeds_left;
      // Task seconds run concurrently: scale by how the wall time compares.
      const double concurrency = std::max(1.0, (leaf_work + merge_work) / std::max(progress.seconds, 1e-9));
      progress.remaining_seconds = work_left / concurrency;
    }
    if (!options.on_progress(progress)) stop = true;
  };

  // Threshold recursion: both children as tasks, then the parent merges them.
  std::function<void(int)> solve = [&](int n) {
    const KdNode& nd = out.tree.node[n];
    if (nd.leaf()) {
      const auto start = std::chrono::steady_clock::now();
      std::vector<Vec3> start_seeds = sample_seeds(nd.box, field, nd.seeds, options.seed + n);
      if (!reaches_voi(nd, nd.box)) {
        seeds[n] = std::move(start_seeds);
        outside[n] = 1;
        report_progress(true, nd.seeds, 0.0, 0.0);
        return;
      }
      const bool late = task_solver.deadline && start >= *task_solver.deadline;
      if (late || stop) {  // the leaf keeps its samples
        seeds[n] = std::move(start_seeds);
        leaf_status[n] = late ? Termination::TimeLimit : Termination::Stopped;
        return;
      }
      SolveResult r = optimise(std::move(start_seeds), Region::of_box(nd.box), energy, task_solver);
      seeds[n] = std::move(r.seeds);
      leaf_iterations[n] = r.iterations;
      leaf_evaluations[n] = r.evaluations;
      leaf_status[n] = r.status;
      seconds[n] = since(start);
      report_progress(true, nd.seeds, seconds[n], r.history.empty() ? 0.0 : r.history.back().energy);
      return;
    }
    parallel_invoke([&] { solve(nd.child[0]); }, [&] { solve(nd.child[1]); });
    const auto start = std::chrono::steady_clock::now();
    std::vector<Vec3>& s = seeds[n];
    for (int c : nd.child) {
      s.insert(s.end(), seeds[c].begin(), seeds[c].end());
      std::vector<Vec3>().swap(seeds[c]);
    }
    const bool stopped = stop;
    Box face = nd.box;  // the cut: a junction's cells lie next to it
    face.lo[nd.axis] = face.hi[nd.axis] = nd.cut;
    outside[n] = !reaches_voi(nd, face);
    merged[n] = merge_children(nd.box, nd.axis, nd.cut, energy, s, task_solver,
                               stopped || outside[n] ? concatenate : options.merge);
    if (stopped) merged[n].status = Termination::Stopped;
    seconds[n] = since(start);
    report_progress(false, nd.seeds, seconds[n], merged[n].energy_after);
  };
  t0 = std::chrono::steady_clock::now();
  solve(0);
  out.report.optimise_wall_seconds = since(t0);
  out.seeds = std::move(seeds[0]);
  for (int n = 0; n < nodes; ++n) {
    const Termination status = out.tree.node[n].leaf() ? leaf_status[n] : merged[n].status;
    if (outside[n]) ++(out.tree.node[n].leaf() ? out.report.outside_leaves : out.report.outside_merges);
    else if (out.report.status == Termination::Converged) out.report.status = status;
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
  out.report.outside = std::move(outside);
  return out;
}

}  // namespace cvtmesh
