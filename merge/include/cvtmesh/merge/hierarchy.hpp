// The hierarchical heuristic over a box (IV-D, Fig. 4): split into a kd-tree,
// optimise every leaf on its own box as a task, then merge siblings bottom-up
// (a parent starts when both children are done), re-optimising junctions.
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include "cvtmesh/kdtree/kdtree.hpp"
#include "cvtmesh/merge/merge.hpp"

namespace cvtmesh {

/// Where the hierarchy stands, after each leaf or merge that ends.
struct HierarchyProgress {
  int leaves_done = 0, leaves = 0, merges_done = 0, merges = 0;
  const char* finished = "";  ///< "leaf" or "merge": what just ended
  double energy = 0;          ///< its final energy (a leaf's on its box, a merge's restricted energy)
  double seconds = 0;         ///< since the optimisation started
  /// Estimated from the seeds still to optimise at the pace so far (merges
  /// counted at the pace of the merges done, or a fifth of a leaf's per seed
  /// before the first one); negative before any leaf has ended.
  double remaining_seconds = -1;
};

struct HierarchyOptions {
  SplitOptions split;
  SolverOptions solver;  ///< for the leaves (Lloyd, progressive L-BFGS) and merges (p, tolerance)
  MergeOptions merge;
  std::uint64_t seed = 1;  ///< leaf sampling: leaf k uses seed + k
  /// Called after each leaf and merge, one call at a time (from the worker
  /// that finished it); returning false stops the run: running leaves and
  /// merges end at their next iteration, leaves not started keep their
  /// samples and merges only concatenate (status stopped).
  std::function<bool(const HierarchyProgress&)> on_progress;
  /// Whether the cells of a node's seeds may reach the VOI (the node, and the
  /// part of its box in question: the leaf's box, or the merge's cut face).
  /// A leaf for which it is false keeps its samples, unoptimised, and a merge
  /// only concatenates: the clip drops those seeds or leaves them outside the
  /// VOI's cells. Empty: every node matters (a VOI that fills its box).
  std::function<bool(const KdNode& node, const Box& part)> reaches_voi;
};

struct HierarchyReport {
  int leaves = 0, merges = 0, junction_seeds = 0;
  int leaf_iterations = 0, leaf_evaluations = 0;    ///< summed over leaves, all stages
  int merge_iterations = 0, merge_evaluations = 0;  ///< summed over merges
  double split_seconds = 0;
  double leaves_seconds = 0;  ///< summed over leaf tasks
  double merges_seconds = 0;  ///< summed over merge tasks
  double optimise_wall_seconds = 0;
  std::vector<MergeReport> merge;  ///< by tree node, for inner nodes
  std::vector<Termination> leaf_status;  ///< by tree node, for leaves
  std::vector<char> outside;  ///< by tree node: too far from the VOI to be optimised (reaches_voi)
  int outside_leaves = 0, outside_merges = 0;
  /// Converged when every optimised leaf and merge converged, else the first other status (in node order).
  Termination status = Termination::Converged;
};

struct HierarchyResult {
  std::vector<Vec3> seeds;
  KdTree tree;
  HierarchyReport report;
};

/// total_seeds seeds over `box`: the split and the leaves' samples follow
/// field's density; leaves and merges minimise `energy`.
HierarchyResult optimise_hierarchy(const Box& box, const Field& field, const EnergyModel& energy, int total_seeds,
                                   const HierarchyOptions& options);

}  // namespace cvtmesh
