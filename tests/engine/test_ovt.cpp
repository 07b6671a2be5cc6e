// Optimal Voronoi Tessellations: the power diagram of the shifted, weighted
// sites, the approximation error E_OVT and its gradient (eq. 16), Lloyd and
// the descent on it.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include "cvtmesh/engine/builtin_domains.hpp"
#include "cvtmesh/engine/convex_function.hpp"
#include "cvtmesh/engine/error.hpp"
#include "cvtmesh/engine/evaluation.hpp"
#include "cvtmesh/engine/ovt.hpp"
#include "cvtmesh/engine/rvd.hpp"
#include "cvtmesh/engine/sampling.hpp"
#include "cvtmesh/engine/solver.hpp"
#include "support/gradient_check.hpp"

using namespace cvtmesh;
using cvtmesh::test::check_gradient_of;
using cvtmesh::test::check_one_sided_of;

namespace {

// E_OVT of a polynomial f is integrated exactly on any fan, so it is smooth
// in the seeds beyond the 1e-6 steps that an Lp energy's cubature needs: a
// step of 1e-5 keeps the truncation below 1e-8 and divides the rounding of
// f - T_i by less (f is up to 1e4 times f - T_i for g2).
constexpr double kStep = 1e-5;
// At optimised seeds the gradient is a hundred times smaller, and that
// rounding (about 1e-16 |f| |V_i| / step) reaches 1e-5 of the floor.
constexpr double kOptimisedTolerance = 1e-4;

std::vector<Vec3> uniform_points(const Box& b, int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Vec3> x(n);
  for (Vec3& y : x) y = b.lo + (b.hi - b.lo).cwiseProduct(Vec3(u(rng), u(rng), u(rng)));
  return x;
}

double tangent(const ConvexFunction& f, const Vec3& x, const Vec3& y) { return f.value(x) + f.gradient(x).dot(y - x); }

bool inside(const ConvexCell& c, const Vec3& y, double eps) {
  for (int k = 0; k < c.face_count(); ++k)
    if (c.face_plane(k).eval(y) > eps * c.face_plane(k).n.norm()) return false;
  return true;
}

}  // namespace

TEST_CASE("OVT: cell i is where the tangent plane at x_i is the highest (eq. 13), and the cells tile the box") {
  const Box box{Vec3(-1, -1, -1), Vec3(1, 1, 1)};
  const Domain voi = make_box(box, 200);
  for (const char* spec : {"g1", "g2", "g3", "aspect:10"}) {
    const ConvexFunction f = make_convex_function(spec, voi);
    const std::vector<Vec3> seeds = uniform_points(box, 300, 7);
    const RestrictedDiagram rvd(Region::of_box(box), seeds, ovt_sites(f, seeds));
    std::vector<std::vector<ConvexCell>> cell(seeds.size());
    double volume = 0;
    for (int i = 0; i < static_cast<int>(seeds.size()); ++i) {
      rvd.cell(i, cell[i]);
      REQUIRE(cell[i].size() == 1);  // a strictly convex f hides no site
      volume += cell[i][0].volume();
      INFO(spec << ": seed " << i);
      CHECK(inside(cell[i][0], seeds[i], 1e-12));  // x_i lies in its own cell
    }
    CHECK(volume == Approx(box.volume()).epsilon(1e-12));
    for (const Vec3& y : uniform_points(box, 2000, 11)) {
      int best = 0;
      for (int j = 1; j < static_cast<int>(seeds.size()); ++j)
        if (tangent(f, seeds[j], y) > tangent(f, seeds[best], y)) best = j;
      INFO(spec << ": point (" << y.transpose() << ") under the tangent plane of seed " << best);
      CHECK(inside(cell[best][0], y, 1e-9));
    }
  }
}

TEST_CASE("OVT: E_OVT of a quadratic f has its closed form") {
  // f = 4x^2 + y^2 + z^2 in [0,1]^3 with one site at the centre:
  // int (f - T) = int 4(x-1/2)^2 + (y-1/2)^2 + (z-1/2)^2 = 6/12; anywhere else
  // it adds the squared distance in the Hessian metric / 2 times the volume.
  const Box box{Vec3::Zero(), Vec3::Ones()};
  const Domain voi = make_box(box, 200);
  const ConvexFunction f = make_convex_function("g1", voi);
  const OvtModel model(f);
  const auto energy = model.at(2, Derivatives::Gradient);
  CHECK(evaluate(Region::of_box(box), *energy, {Vec3(0.5, 0.5, 0.5)}).energy == Approx(0.5).epsilon(1e-13));
  const Vec3 x(0.2, 0.7, 0.4), d = x - Vec3::Constant(0.5);
  const Evaluation ev = evaluate(Region::voi(voi), *energy, {x});
  CHECK(ev.energy == Approx(0.5 + 4 * d.x() * d.x() + d.y() * d.y() + d.z() * d.z()).epsilon(1e-12));
  // eq. (16): |V| Hess f (x - b)
  const Vec3 g = Vec3(8, 2, 2).cwiseProduct(d);
  CHECK((ev.gradient[0] - g).norm() <= 1e-12 * g.norm());
}

TEST_CASE("OVT: the gradient is that of the energy computed (central differences to 1e-5) on every built-in function and domain", "[integration]") {
  std::vector<std::pair<const char*, Domain>> domains;
  domains.emplace_back("box", make_box(Box{Vec3(-1, -1, -1), Vec3(1, 1, 1)}, 200));
  domains.emplace_back("cube6", make_cube_grid(6));
  domains.emplace_back("torus", make_torus(1.0, 0.4, 500));
  domains.emplace_back("sphere-hole", make_sphere_hole());
  for (const auto& [name, voi] : domains) {
    const Region region = Region::voi(voi);
    for (const char* spec : {"g1", "g2", "g3", "aspect:4"}) {
      const ConvexFunction f = make_convex_function(spec, voi);
      const OvtModel model(f);
      std::vector<Vec3> seeds = sample_seeds(voi, model.size_field(), 120, 3);
      check_gradient_of(region, *model.at(2, Derivatives::Total), seeds, 7,
                        std::string(name) + " " + spec + " random", 1e-5, kStep);
      SolverOptions opt;
      opt.lloyd_iterations = 10;
      opt.max_iterations = 10;
      seeds = optimise(seeds, region, model, opt).seeds;
      check_gradient_of(region, *model.at(2, Derivatives::Total), seeds, 7,
                        std::string(name) + " " + spec + " optimised", kOptimisedTolerance, kStep);
    }
    // g2 as a user's f of unknown degree: the gradient then carries the
    // cubature points' motion, which cancels to rounding here.
    ConvexFunction user = make_convex_function("g2", voi);
    user.set_polynomial_degree(0);
    check_gradient_of(region, *OvtModel(user).at(2, Derivatives::Total), sample_seeds(voi, OvtModel(user).size_field(), 120, 3),
                      20, std::string(name) + " g2 of unknown degree", 1e-5, kStep);
  }
}

TEST_CASE("OVT: the gradient with a density modulation and with differenced derivatives") {
  const Box box{Vec3(-1, -1, -1), Vec3(1, 1, 1)};
  const Domain voi = make_box(box, 200);
  const Region region = Region::voi(voi);
  // g2 given by its values only: gradient and Hessian by central differences.
  const ConvexFunction exact = make_convex_function("g2", voi);
  ConvexFunction differenced("g2-values", [&exact](const Vec3& y) { return exact.value(y); });
  differenced.set_length_scale(voi.diagonal());
  const Vec3 y(0.3, -0.6, 0.2);
  CHECK((differenced.gradient(y) - exact.gradient(y)).norm() <= 1e-8 * exact.gradient(y).norm());
  CHECK((differenced.hessian(y) - exact.hessian(y)).norm() <= 1e-6 * exact.hessian(y).norm());
  // The differenced gradient's rounding (1e-10) moves T_i unevenly with x_i:
  // differences of the energy over larger steps see less of it.
  const std::vector<Vec3> seeds = uniform_points(box, 150, 5);
  check_gradient_of(region, *OvtModel(differenced).at(2, Derivatives::Total), seeds, 9, "g2 differenced", 1e-4, 10 * kStep);
  // rho = 1 + |y|^2 / 2: cubature of degree 5 is exact for f = g1 (degree 4 with rho).
  const ConvexFunction g1 = make_convex_function("g1", voi);
  const OvtModel modulated(g1, [](const Vec3& p) { return 1 + 0.5 * p.squaredNorm(); });
  check_gradient_of(region, *modulated.at(2, Derivatives::Total), seeds, 9, "g1 modulated", 1e-5, kStep);
}

TEST_CASE("OVT: where the cubature is not exact (a sizing field, a user's f), the gradient is that of the energy computed, on a lattice too") {
  // The density of eq. (25) for a sizing field rising away from the centre is
  // rational in y (it varies 32 times over the box), so the cubature energy
  // is not the exact integral: eq. (16) alone, the exact integral's gradient,
  // is 1.3e-2 off at random seeds; with the cubature points' motion, 2e-8.
  const Box box{Vec3(-1, -1, -1), Vec3(1, 1, 1)};
  const Domain voi = make_box(box, 200);
  const Region region = Region::voi(voi);
  const ConvexFunction f = make_convex_function("aspect:2", voi);
  const OvtModel sized(f, ovt_sizing_density(f, [](const Vec3& y) { return 0.3 + 0.1 * y.squaredNorm(); }));
  check_gradient_of(region, *sized.at(2, Derivatives::Total), uniform_points(box, 150, 7), 3, "random, sized", 1e-5, kStep);
  // Seeds on a lattice under a quadratic f: the power diagram is an affine
  // image of the lattice's Voronoi diagram, eight cells at every node, so any
  // step changes the cells' combinatorics and the cubature energy has a kink
  // there (central differences 2e-5 of the largest component away from the
  // gradient, which symmetry makes zero). The gradient must be one of the
  // one-sided derivatives. (A fan from each piece's vertex mean made the
  // energy jump there: differences 7e3 times the gradient.)
  std::vector<Vec3> lattice;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j)
      for (int k = 0; k < 5; ++k) lattice.emplace_back(-0.8 + 0.4 * i, -0.8 + 0.4 * j, -0.8 + 0.4 * k);
  check_one_sided_of(region, *sized.at(2, Derivatives::Total), lattice, 3, "lattice, sized", 1e-5, kStep);
  // A user's f that no rule integrates exactly, with its analytic derivatives:
  // eq. (16) alone is 0.13 off, with the points' motion 2e-7.
  const ConvexFunction user(
      "cosh", [](const Vec3& y) { return std::cosh(4 * y.x()) + y.y() * y.y() + 0.5 * y.z() * y.z(); },
      [](const Vec3& y) { return Vec3(4 * std::sinh(4 * y.x()), 2 * y.y(), y.z()); },
      [](const Vec3& y) { return Vec3(16 * std::cosh(4 * y.x()), 2, 1).asDiagonal().toDenseMatrix(); });
  check_gradient_of(region, *OvtModel(user).at(2, Derivatives::Total), uniform_points(box, 150, 3), 3, "cosh", 1e-5, kStep);
}

TEST_CASE("OVT: Lloyd and L-BFGS decrease E_OVT and converge at the defaults") {
  const Domain voi = make_box(Box{Vec3(-1, -1, -1), Vec3(1, 1, 1)}, 200);
  const Region region = Region::voi(voi);
  const ConvexFunction f = make_convex_function("g2", voi);
  const OvtModel model(f);
  const std::vector<Vec3> start = sample_seeds(voi, model.size_field(), 300, 1);
  const double e0 = evaluate(region, *model.at(2, Derivatives::Total), start).energy;
  const SolveResult r = optimise(start, region, model, SolverOptions{});
  CHECK(r.status == Termination::Converged);
  double previous = e0;
  for (const IterationRecord& it : r.history) {
    if (it.stage == Stage::Lloyd) continue;  // a Lloyd record holds the energy before its step
    CHECK(it.energy <= previous * (1 + 1e-12));
    previous = it.energy;
  }
  const Evaluation ev = evaluate(region, *model.at(2, Derivatives::Total), r.seeds);
  CHECK(ev.energy < 0.7 * e0);
  // The optimum puts each site near its cell's barycentre (eq. 16).
  double worst = 0, h = std::cbrt(voi.volume() / r.seeds.size());
  for (std::size_t i = 0; i < r.seeds.size(); ++i) worst = std::max(worst, (ev.cell[i].moment / ev.cell[i].mass - r.seeds[i]).norm());
  CHECK(worst < 0.05 * h);
}

TEST_CASE("OVT: inputs that are not a convex function are rejected by name") {
  const Domain voi = make_box(Box{Vec3(-1, -1, -1), Vec3(1, 1, 1)}, 200);
  CHECK_THROWS_WITH(make_convex_function("g4", voi), Catch::Contains("unknown convex function 'g4'"));
  CHECK_THROWS_WITH(make_convex_function("aspect:-2", voi), Catch::Contains("aspect:A needs a positive number"));
  const ConvexFunction saddle("saddle", [](const Vec3& y) { return y.x() * y.x() - y.y() * y.y() + y.z() * y.z(); });
  CHECK_THROWS_WITH(check_convexity(saddle, voi), Catch::Contains("'saddle': the Hessian is not positive semi-definite"));
  const ConvexFunction nan("nan", [](const Vec3& y) { return y.x() > 0.5 ? NAN : y.squaredNorm(); });
  CHECK_THROWS_WITH(check_convexity(nan, voi), Catch::Contains("'nan': the value or gradient is not finite"));
  CHECK_NOTHROW(check_convexity(make_convex_function("g3", voi), voi));  // semi-definite on z = 0
  ConvexFunction g3 = make_convex_function("g3", voi);
  CHECK(g3.polynomial_degree() == 4);
  CHECK_THROWS_WITH(g3.set_polynomial_degree(-1), Catch::Contains("'g3': a polynomial degree must be >= 0"));
  CHECK_THROWS_AS(OvtModel(make_convex_function("g1", voi)).at(4, Derivatives::Total), InputError);
}

// The paper's argument (section 3.2, "Associated primal triangulations"): T is
// embedded asymptotically, where p = grad f / 2 is nearly affine over each
// tetrahedron. Where f is quadratic (g1, aspect) that is everywhere, and no
// tetrahedron may invert. 400 seeds do not resolve g2's and g3's Hessians (no
// tetrahedron has them within 20% at its corners; g2's 12 x^2 + 2 is 7.5 at
// x = 0.68 and 11.7 at 0.9), and there one tetrahedron of 1,709 (g2, near the
// box's corner) inverts: at most 0.2% may.
TEST_CASE("OVT: the dual triangulation T carried over to the optimised sites is embedded (no inverted tetrahedra)", "[integration]") {
  std::vector<std::pair<Domain, std::vector<const char*>>> cases;
  cases.emplace_back(make_box(Box{Vec3(-1, -1, -1), Vec3(1, 1, 1)}, 200),
                     std::vector<const char*>{"g1", "g2", "g3", "aspect:10"});
  cases.emplace_back(make_sphere(), std::vector<const char*>{"aspect:4"});
  for (const auto& [voi, functions] : cases)
    for (const char* spec : functions) {
      const ConvexFunction f = make_convex_function(spec, voi);
      const OvtModel model(f);
      const Region region = Region::voi(voi);
      const std::vector<Vec3> seeds = optimise(sample_seeds(voi, model.size_field(), 400, 2), region, model, {}).seeds;
      const auto tets = ovt_dual_triangulation(f, seeds, region);
      INFO(voi.source() << " " << spec << ": " << tets.size() << " tetrahedra");
      CHECK(tets.size() > 3 * seeds.size());
      int inverted = 0, inverted_resolved = 0;
      for (const auto& t : tets) {
        if (tet_volume(seeds[t[0]], seeds[t[1]], seeds[t[2]], seeds[t[3]]) > 0) continue;
        ++inverted;
        double largest = 0, spread = 0;
        for (int a = 0; a < 4; ++a) {
          largest = std::max(largest, f.hessian(seeds[t[a]]).norm());
          for (int b = a + 1; b < 4; ++b) spread = std::max(spread, (f.hessian(seeds[t[a]]) - f.hessian(seeds[t[b]])).norm());
        }
        if (spread <= 0.2 * largest) ++inverted_resolved;
      }
      INFO(inverted << " inverted, " << inverted_resolved << " of them where the Hessian varies by less than 20%");
      CHECK(inverted_resolved == 0);
      CHECK(static_cast<std::size_t>(inverted) <= tets.size() / 500);
    }
}
