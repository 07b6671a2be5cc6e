// Adaptive subdivision of the hierarchical method (IV-D1): the bounding box is
// split recursively into leaves of equal weight that are as cube-like as
// possible.
//
// For each axis i the cut t minimises eq. (7),
//   delta_i(t) = | int_node w - 2 int_{[a,t] x R} w |,
// unimodal in t, by golden-section search; the integrals come from VEGAS.
// Of the three cuts, the one whose worse child is the most cube-like wins.
// Seeds are shared in proportion to the weights (eq. 8).
//
// The weight w is the optimal seed density of the Lp energy,
// |det M|^(p/(p+3)) (seed_density in field.hpp), where the paper integrates
// rho itself. Leaves keep their seed counts, so the shares must be those of
// the optimum: with rho, a dense core gets rho / rho^(3/7) too many seeds at
// p = 4, and on BD with 16 leaves the leaves' energy was 1.29 times the exact
// method's (0.985 with the seed density).
#pragma once
#include <cstdint>
#include <vector>

#include "cvtmesh/engine/field.hpp"
#include "cvtmesh/kdtree/vegas.hpp"

namespace cvtmesh {

struct KdNode {
  Box box;
  int seeds = 0;
  Estimate weight;  ///< int_box w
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
  /// --depth: levels of the tree at most, the root being level 1, as the
  /// paper counts (its H1 "differs from exact only in clipping once": one
  /// leaf); depth d allows up to 2^(d-1) leaves. 0 sets no bound: nodes split
  /// until they hold about leaf_seeds, the subdivision the paper found the
  /// most efficient (section VI; it bounded the depth only to compare depths).
  int max_depth = 0;
  int leaf_seeds = 1000;    ///< split while a node holds more than 1.5x this
  int vegas_calls = 2000;   ///< samples per VEGAS iteration
  double relative_tolerance = 1e-3;  ///< golden section stops at this fraction of the side
  std::uint64_t seed = 1;
  int p = 2;                ///< the power of the energy, which sets the weight w
  void validate() const;    ///< throws InputError
};

/// Longest over shortest side.
double box_shape_ratio(const Box& b);

/// Splits `box` for `total_seeds` seeds of field.
KdTree split(const Box& box, const Field& field, int total_seeds, const SplitOptions& options);

}  // namespace cvtmesh
