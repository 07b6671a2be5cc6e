#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>

#include "cvtmesh/engine/builtin_domains.hpp"
#include "cvtmesh/kdtree/kdtree.hpp"

using namespace cvtmesh;

namespace {
// rho = exp(x + 2y), M = rho^(1/p) I: the seed density is rho^s with
// s = 3 / (p + 3) (s = 1: rho itself), z-independent: int over [lo, hi] in closed form.
double exact_weight(const Box& b, double s = 1) {
  return (std::exp(s * b.hi.x()) - std::exp(s * b.lo.x())) / s *
         (std::exp(2 * s * b.hi.y()) - std::exp(2 * s * b.lo.y())) / (2 * s) * (b.hi.z() - b.lo.z());
}
Field exponential_field() {
  return Field("exp", [](const Vec3& y) { return std::exp(y.x() + 2 * y.y()); },
               [](const Vec3&) -> Mat3 { return Mat3::Identity(); }, [](const Vec3&) -> Vec3 { return Vec3::Ones(); });
}
}  // namespace

TEST_CASE("VEGAS integrates an analytic density within its error estimate") {
  const Field f = exponential_field();
  Box b;
  b.lo = Vec3(-0.5, 0, 0);
  b.hi = Vec3(1, 1, 2);
  const Estimate e = vegas_integrate(b, [&](const Vec3& y) { return f.density(y); }, 5000, 3);
  CHECK(e.error > 0);
  CHECK(e.error < 1e-2 * e.value);
  CHECK(std::abs(e.value - exact_weight(b)) <= 4 * e.error);
  // Fixed seed: the same box gives the same estimate.
  CHECK(vegas_integrate(b, [&](const Vec3& y) { return f.density(y); }, 5000, 3).value == e.value);
}

TEST_CASE("the kd-tree covers the box exactly with leaves of equal weight") {
  const Field f = exponential_field();
  Box b;
  b.hi = Vec3(2, 1, 1);
  SplitOptions opt;
  opt.max_depth = 4;
  opt.leaf_seeds = 100;
  opt.p = 4;
  const double s = 3.0 / (opt.p + 3);
  const KdTree tree = split(b, f, 1600, opt);
  const auto leaves = tree.leaves();
  REQUIRE(leaves.size() == 8);
  double volume = 0;
  int seeds = 0;
  const double target = exact_weight(b, s) / 8;
  for (int l : leaves) {
    const KdNode& n = tree.node[l];
    volume += n.box.volume();
    seeds += n.seeds;
    // The leaf's estimated weight agrees with the exact integral over its box
    // within the integrator's error (4 sigma, plus the golden section's 1e-3).
    CHECK(std::abs(n.weight.value - exact_weight(n.box, s)) <= 4 * n.weight.error + 1e-3 * target);
    CHECK(exact_weight(n.box, s) == Approx(target).epsilon(0.02));
  }
  CHECK(volume == Approx(b.volume()).epsilon(1e-12));
  CHECK(seeds == 1600);
  // Children partition their parent: same box but along the cut.
  for (const KdNode& n : tree.node) {
    if (n.leaf()) continue;
    const Box &a = tree.node[n.child[0]].box, &c = tree.node[n.child[1]].box;
    CHECK(a.lo == n.box.lo);
    CHECK(c.hi == n.box.hi);
    CHECK(a.hi[n.axis] == n.cut);
    CHECK(c.lo[n.axis] == n.cut);
    CHECK(a.volume() + c.volume() == Approx(n.box.volume()).epsilon(1e-12));
  }
}

TEST_CASE("cuts keep the leaves cube-like and stop at the leaf size") {
  const Domain d = make_cube_grid(1);
  const Field iso = make_field("iso", d);
  Box b;
  b.hi = Vec3(4, 1, 1);
  SplitOptions opt;
  opt.leaf_seeds = 1000;
  const KdTree tree = split(b, iso, 4000, opt);
  // 4000 > 1.5 x 1000: split twice along x, into four unit cubes of 1000 seeds.
  const auto leaves = tree.leaves();
  REQUIRE(leaves.size() == 4);
  for (int l : leaves) {
    CHECK(box_shape_ratio(tree.node[l].box) == Approx(1.0).epsilon(0.01));
    CHECK(tree.node[l].seeds == Approx(1000).margin(10));
  }
  CHECK(tree.node[0].axis == 0);
}

TEST_CASE("invalid split options are rejected") {
  SplitOptions opt;
  opt.max_depth = -1;
  CHECK_THROWS(opt.validate());
  opt.max_depth = 22;
  CHECK_THROWS(opt.validate());
  opt.max_depth = 3;
  opt.leaf_seeds = 0;
  CHECK_THROWS(opt.validate());
  opt.leaf_seeds = 10;
  opt.p = 0;
  CHECK_THROWS(opt.validate());
}

TEST_CASE("the seed density of the Lp optimum is |det M|^(p/(p+3))") {
  const Field f = exponential_field();
  const Vec3 y(0.3, 0.2, 0.7);
  for (int p : {2, 4, 8}) CHECK(seed_density(f, y, p) == Approx(std::pow(f.density(y), 3.0 / (p + 3))).epsilon(1e-12));
}

TEST_CASE("depth counts the tree's levels as the paper does: 1 is a single leaf, d allows 2^(d-1) leaves") {
  const Field f = exponential_field();
  SplitOptions opt;
  opt.leaf_seeds = 10;
  opt.p = 4;
  for (int depth : {1, 2, 3, 5}) {
    opt.max_depth = depth;
    const KdTree tree = split(Box{}, f, 10000, opt);
    INFO("depth " << depth);
    CHECK(tree.leaves().size() == std::size_t(1) << (depth - 1));
    for (const KdNode& nd : tree.node) CHECK(nd.depth < depth);
  }
}

TEST_CASE("with no depth bound, nodes split until every leaf holds at most 1.5 times the leaf seeds", "[integration]") {
  const Field f = exponential_field();
  SplitOptions opt;  // max_depth 0, the default
  opt.leaf_seeds = 25;
  opt.p = 4;
  const KdTree tree = split(Box{}, f, 6000, opt);
  int leaves = 0, seeds = 0, deepest = 0;
  for (const KdNode& nd : tree.node) {
    deepest = std::max(deepest, nd.depth);
    if (!nd.leaf()) {
      CHECK(nd.seeds > 1.5 * opt.leaf_seeds);
      continue;
    }
    ++leaves;
    seeds += nd.seeds;
    CHECK(nd.seeds <= 1.5 * opt.leaf_seeds);
  }
  CHECK(seeds == 6000);
  CHECK(leaves >= 6000 / 38);  // 6000 / (1.5 * 25) = 160 leaves at the least
  CHECK(deepest >= 8);         // deeper than the former default bound of 8 levels
}
