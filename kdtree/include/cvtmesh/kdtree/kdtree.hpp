// Adaptive subdivision of the hierarchical method (IV-D1): the bounding box is
// split recursively into leaves of equal weight (integral of rho) that are as
// cube-like as possible.
//
// For each axis i the cut t minimises eq. (7),
//   delta_i(t) = | int_node rho - 2 int_{[a,t] x R} rho |,
// unimodal in t, by golden-section search; the integrals come from VEGAS.
// Of the three cuts, the one whose worse child is the most cube-like wins.
// Seeds are shared in proportion to the weights (eq. 8).
#pragma once
#include <cstdint>
#include <vector>

#include "cvtmesh/engine/field.hpp"
#include "cvtmesh/kdtree/vegas.hpp"

namespace cvtmesh {

struct KdNode {
  Box box;
  int seeds = 0;
  Estimate weight;  ///< int_box rho
  int depth = 0;
  int parent = -1;
  int child[2] = {-1, -1};
  int axis = -1;      ///< cut axis, -1 for a leaf
  double cut = 0;     ///< cut position along axis
  bool leaf() const { return child[0] < 0; }
};

struct KdTree {
  std::vector<KdNode> node;  ///< node 0 is the root; children after parents
  std::vector<int> leaves() const;
};

struct SplitOptions {
  int max_depth = 8;        ///< --depth
  int leaf_seeds = 1000;    ///< split while a node holds more than 1.5x this
  int vegas_calls = 2000;   ///< samples per VEGAS iteration
  double relative_tolerance = 1e-3;  ///< golden section stops at this fraction of the side
  std::uint64_t seed = 1;
  void validate() const;    ///< throws InputError
};

/// Longest over shortest side.
double box_shape_ratio(const Box& b);

/// Splits `box` for `total_seeds` seeds of density field.density.
KdTree split(const Box& box, const Field& field, int total_seeds, const SplitOptions& options);

}  // namespace cvtmesh
