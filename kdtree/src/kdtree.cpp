#include "cvtmesh/kdtree/kdtree.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "cvtmesh/engine/error.hpp"
#include "cvtmesh/engine/parallel.hpp"

namespace cvtmesh {

std::vector<int> KdTree::leaves() const {
  std::vector<int> out;
  for (std::size_t i = 0; i < node.size(); ++i)
    if (node[i].leaf()) out.push_back(static_cast<int>(i));
  return out;
}

void SplitOptions::validate() const {
  if (max_depth < 0 || max_depth > 21)
    throw InputError("depth must be in 1..21, or 0 for no bound (got " + std::to_string(max_depth) + ")");
  if (leaf_seeds < 1) throw InputError("leaf seeds must be at least 1");
  if (vegas_calls < 100) throw InputError("VEGAS calls must be at least 100");
  if (p < 2) throw InputError("the power p must be at least 2");
}

double box_shape_ratio(const Box& b) {
  const Vec3 e = b.hi - b.lo;
  return e.maxCoeff() / e.minCoeff();
}

namespace {

// Golden-section search of a unimodal function on [a, b].
double golden_section(const std::function<double(double)>& f, double a, double b, double tolerance) {
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - g * (b - a), d = a + g * (b - a);
  double fc = f(c), fd = f(d);
  while (b - a > tolerance) {
    if (fc < fd) {
      b = d, d = c, fd = fc;
      c = b - g * (b - a);
      fc = f(c);
    } else {
      a = c, c = d, fc = fd;
      d = a + g * (b - a);
      fd = f(d);
    }
  }
  return 0.5 * (a + b);
}

Box half(const Box& b, int axis, double t, int side) {
  Box h = b;
  (side == 0 ? h.hi : h.lo)[axis] = t;
  return h;
}

}  // namespace

KdTree split(const Box& box, const Field& field, int total_seeds, const SplitOptions& options) {
  options.validate();
  const int p = options.p;
  const auto weight = [&field, p](const Vec3& y) { return seed_density(field, y, p); };
  KdTree tree;
  KdNode root;
  root.box = box;
  root.seeds = total_seeds;
  root.weight = vegas_integrate(box, weight, options.vegas_calls, options.seed);
  tree.node.push_back(root);
  // Level by level: the cuts of one level are searched concurrently, then the
  // children are appended in their parents' order, so that node ids, random
  // seeds and the tree do not depend on the thread count.
  struct Cut {
    double t = 0, ratio = std::numeric_limits<double>::infinity();  // infinite: not searched
    Estimate weight[2];
  };
  for (std::size_t begin = 0, end = 1; begin < end; begin = end, end = tree.node.size()) {
    std::vector<std::size_t> open;
    for (std::size_t n = begin; n < end; ++n) {
      const KdNode& nd = tree.node[n];
      const bool deeper = options.max_depth == 0 || nd.depth + 1 < options.max_depth;
      if (deeper && nd.seeds > 1.5 * options.leaf_seeds && nd.seeds >= 2) open.push_back(n);
    }
    std::vector<Cut> cut(3 * open.size());
    auto search = [&](std::size_t k) {
      const std::size_t n = open[k / 3];
      const int a = static_cast<int>(k % 3);
      const KdNode& nd = tree.node[n];
      const std::uint64_t seed = options.seed + 7919 * (n + 1);
      auto left = [&](double t) { return vegas_integrate(half(nd.box, a, t, 0), weight, options.vegas_calls, seed); };
      auto delta = [&](double t) { return std::abs(nd.weight.value - 2 * left(t).value); };  // eq. (7)
      const double lo = nd.box.lo[a], hi = nd.box.hi[a];
      const double t = golden_section(delta, lo, hi, options.relative_tolerance * (hi - lo));
      cut[k].t = t;
      cut[k].ratio = std::max(box_shape_ratio(half(nd.box, a, t, 0)), box_shape_ratio(half(nd.box, a, t, 1)));
    };
    // Wherever an axis is cut, its worse child is at least as elongated as the
    // halves of a cut in the middle (the shape ratio is quasi-convex in the cut
    // side's length). The axes of least bound are searched first; the others
    // only if their bound does not exceed the best ratio found, since otherwise
    // they cannot win: the tree is the one that searching all three gives.
    std::vector<double> bound(cut.size());
    for (std::size_t k = 0; k < cut.size(); ++k) {
      const Box& b = tree.node[open[k / 3]].box;
      const int a = static_cast<int>(k % 3);
      bound[k] = box_shape_ratio(half(b, a, 0.5 * (b.lo[a] + b.hi[a]), 0));
    }
    for (int phase = 0; phase < 2; ++phase) {
      std::vector<std::size_t> todo;
      for (std::size_t m = 0; m < open.size(); ++m) {
        const double* bm = &bound[3 * m];
        const double lowest = std::min({bm[0], bm[1], bm[2]});
        const double found = std::min({cut[3 * m].ratio, cut[3 * m + 1].ratio, cut[3 * m + 2].ratio});
        for (int a = 0; a < 3; ++a)
          if (phase == 0 ? bm[a] == lowest : (std::isinf(cut[3 * m + a].ratio) && bm[a] <= found))
            todo.push_back(3 * m + a);
      }
      parallel_for(todo.size(), [&](std::size_t i) { search(todo[i]); }, 1);
    }
    std::vector<int> best(open.size(), 0);
    for (std::size_t m = 0; m < open.size(); ++m)
      for (int a = 1; a < 3; ++a)
        if (cut[3 * m + a].ratio < cut[3 * m + best[m]].ratio) best[m] = a;
    // Each child's weight gets its own estimate, so that its error bar is its own.
    parallel_for(2 * open.size(), [&](std::size_t k) {
      const std::size_t m = k / 2, n = open[m];
      const int side = static_cast<int>(k % 2);
      Cut& c = cut[3 * m + best[m]];
      c.weight[side] = vegas_integrate(half(tree.node[n].box, best[m], c.t, side), weight, options.vegas_calls,
                                       options.seed + 7919 * (n + 1) + 1 + side);
    }, 1);
    for (std::size_t m = 0; m < open.size(); ++m) {
      const std::size_t n = open[m];
      const Cut& c = cut[3 * m + best[m]];
      const KdNode nd = tree.node[n];
      // eq. (8): seeds in proportion to the weights.
      int s0 = static_cast<int>(std::lround(nd.seeds * c.weight[0].value / (c.weight[0].value + c.weight[1].value)));
      s0 = std::min(std::max(s0, 1), nd.seeds - 1);
      for (int side = 0; side < 2; ++side) {
        KdNode ch;
        ch.box = half(nd.box, best[m], c.t, side);
        ch.depth = nd.depth + 1;
        ch.parent = static_cast<int>(n);
        ch.weight = c.weight[side];
        ch.seeds = side == 0 ? s0 : nd.seeds - s0;
        tree.node[n].child[side] = static_cast<int>(tree.node.size());
        tree.node.push_back(ch);
      }
      tree.node[n].axis = best[m];
      tree.node[n].cut = c.t;
    }
  }
  return tree;
}

}  // namespace cvtmesh
