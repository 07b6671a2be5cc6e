#include "cvtmesh/kdtree/kdtree.hpp"

#include <cmath>
#include <functional>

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
  if (max_depth < 0 || max_depth > 20) throw InputError("depth must be in 0..20 (got " + std::to_string(max_depth) + ")");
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
  // Breadth-first: node ids grow with depth, children after their parent.
  for (std::size_t n = 0; n < tree.node.size(); ++n) {
    const KdNode nd = tree.node[n];
    if (nd.depth >= options.max_depth || nd.seeds <= 1.5 * options.leaf_seeds || nd.seeds < 2) continue;
    struct Cut {
      double t, ratio;
    } cut[3];
    const std::uint64_t seed = options.seed + 7919 * (n + 1);
    parallel_for(3, [&](std::size_t axis) {
      const int a = static_cast<int>(axis);
      auto left = [&](double t) { return vegas_integrate(half(nd.box, a, t, 0), weight, options.vegas_calls, seed); };
      auto delta = [&](double t) { return std::abs(nd.weight.value - 2 * left(t).value); };  // eq. (7)
      const double lo = nd.box.lo[a], hi = nd.box.hi[a];
      const double t = golden_section(delta, lo, hi, options.relative_tolerance * (hi - lo));
      cut[axis] = {t, std::max(box_shape_ratio(half(nd.box, a, t, 0)), box_shape_ratio(half(nd.box, a, t, 1)))};
    }, 1);
    int best = 0;
    for (int a = 1; a < 3; ++a)
      if (cut[a].ratio < cut[best].ratio) best = a;
    for (int side = 0; side < 2; ++side) {
      KdNode ch;
      ch.box = half(nd.box, best, cut[best].t, side);
      ch.depth = nd.depth + 1;
      ch.parent = static_cast<int>(n);
      // Each child's weight gets its own estimate, so that its error bar is its own.
      ch.weight = vegas_integrate(ch.box, weight, options.vegas_calls, seed + 1 + side);
      tree.node[n].child[side] = static_cast<int>(tree.node.size());
      tree.node.push_back(ch);
    }
    // eq. (8): seeds in proportion to the weights.
    KdNode& c0 = tree.node[tree.node[n].child[0]];
    KdNode& c1 = tree.node[tree.node[n].child[1]];
    c0.seeds = static_cast<int>(std::lround(nd.seeds * c0.weight.value / (c0.weight.value + c1.weight.value)));
    c0.seeds = std::min(std::max(c0.seeds, 1), nd.seeds - 1);
    c1.seeds = nd.seeds - c0.seeds;
    tree.node[n].axis = best;
    tree.node[n].cut = cut[best].t;
  }
  return tree;
}

}  // namespace cvtmesh
