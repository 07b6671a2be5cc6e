// The hierarchical heuristic over a box (IV-D, Fig. 4): split into a kd-tree,
// optimise every leaf on its own box as a task, then merge siblings bottom-up
// (a parent starts when both children are done), re-optimising junctions.
#pragma once
#include <cstdint>
#include <vector>

#include "cvtmesh/kdtree/kdtree.hpp"
#include "cvtmesh/merge/merge.hpp"

namespace cvtmesh {

struct HierarchyOptions {
  SplitOptions split;
  SolverOptions solver;  ///< for the leaves (Lloyd, progressive L-BFGS) and merges (p, tolerance)
  MergeOptions merge;
  std::uint64_t seed = 1;  ///< leaf sampling: leaf k uses seed + k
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
  /// Converged when every leaf and merge converged, else the first other status (in node order).
  Termination status = Termination::Converged;
};

struct HierarchyResult {
  std::vector<Vec3> seeds;
  KdTree tree;
  HierarchyReport report;
};

/// total_seeds seeds over `box`, following field.
HierarchyResult optimise_hierarchy(const Box& box, const Field& field, int total_seeds,
                                   const HierarchyOptions& options);

}  // namespace cvtmesh
