// Regression tests of the whole exact pipeline on the box and the torus.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iomanip>
#include <vector>

#include "cvtmesh/cvtmesh.hpp"
#include "cvtmesh/engine/builtin_domains.hpp"
#include "cvtmesh/engine/parallel.hpp"
#include "support/thread_runs.hpp"

using namespace cvtmesh;

namespace {

Options small_run(int p) {
  Options opt;
  opt.seeds = 500;
  opt.solver.p = p;
  opt.solver.lloyd_iterations = 10;
  opt.solver.max_iterations = 15;
  return opt;
}

// 200 seeds and 5 iterations: for comparing two runs of the same input.
Options short_run() {
  Options opt = small_run(4);
  opt.seeds = 200;
  opt.solver.max_iterations = 5;
  return opt;
}

void check_run(const Result& r, const Domain& d) {
  // Energies never increase within a stage.
  const auto& h = r.report.history;
  for (std::size_t k = 1; k < h.size(); ++k)
    if (h[k].stage == h[k - 1].stage && h[k].p == h[k - 1].p) CHECK(h[k].energy <= h[k - 1].energy * (1 + 1e-12));
  // The cells tile the VOI and every cell closes up (facet pairing).
  CHECK(r.report.valid);
  CHECK(r.report.cells_volume == Approx(d.volume()).epsilon(1e-9));
  CHECK(r.report.cells == 500);
}

}  // namespace

// Stored energies: computed by this code at the commits that last changed the
// descent on purpose: the per-seed trust region and the bounding box that no
// seed may leave (the box moved from 4.4760690286779111e-06, +0.5% after 15
// iterations), then the gradient of the cubature energy itself, with cells cut
// into tetrahedra from the seed and the feet of its faces (the torus's radial
// field varies: it moved from 0.00014565655455213607, +6e-6), then the box's
// tetrahedra (a grid instead of TetGen's quality mesh: other initial seeds;
// 4.4985587520001388e-06 before, still far from converged after 15 iterations),
// then Lloyd in the metric of the uniform anisotropy (4.6732096255727443e-06 before),
// then the torus tetrahedralised as a volume of revolution instead of by
// TetGen (the same polyhedron, other initial seeds: 0.000145664566271563
// before, +0.27% after 15 iterations), then the line search's first trial
// step taken from the previous decrease instead of the full step (steps no
// longer than the overshooting full ones: after 15 iterations the box is
// +0.5% from 4.4406614849197102e-06, the torus +0.06% from 0.00014606442008440658),
// then the radial field (uniform density) sampled once per fan tetrahedron
// instead of at every cubature point (the torus -0.013% from 0.0001461518870552182).
// Tolerance 1e-6 relative: the pipeline is deterministic (fixed seed, sums in
// seed order), so only a change of compiler or of floating-point environment
// may move it, and such a change should be looked at.
constexpr double REGRESSION_BOX_ENERGY = 4.4617721823683411e-06;
constexpr double REGRESSION_TORUS_ENERGY = 0.00014613342102466896;

// Runs the stored case and compares its final energy with the stored value.
void check_regression(const std::string& domain, const std::string& field, double stored) {
  const Domain d = load_domain(domain);
  const Result r = mesh(d, make_field(field, d), small_run(4));
  check_run(r, d);
  INFO("energy " << std::setprecision(17) << r.report.energy);
  CHECK(r.report.energy == Approx(stored).epsilon(1e-6));
}

TEST_CASE("regression: box, constant anisotropy, p = 4, N = 500") {
  check_regression("box", "constant", REGRESSION_BOX_ENERGY);
}

TEST_CASE("regression: torus, radial anisotropy, p = 4, N = 500", "[integration]") {
  check_regression("torus", "radial", REGRESSION_TORUS_ENERGY);
}

TEST_CASE("the same input gives the same mesh for 1 and 2 threads") {
  const Domain box = make_cube_grid(4);
  // levy varies (by cubature), radial too (sampled by the tetrahedron);
  // constant runs Lloyd in its metric, on the mapped VOI.
  for (const char* spec : {"levy", "radial", "constant"}) {
    INFO(spec);
    const Field field = make_field(spec, box);
    const auto [one, two] = test::run_on_one_and_two_threads(box, field, short_run());
    REQUIRE(one.seeds.size() == two.seeds.size());
    for (std::size_t i = 0; i < one.seeds.size(); ++i) CHECK(one.seeds[i] == two.seeds[i]);
    CHECK(one.mesh.face_points == two.mesh.face_points);
    CHECK(one.report.energy == two.report.energy);
  }
}

TEST_CASE("without the quality report, the same mesh with no quality measures and no cell arrays") {
  const Domain box = make_cube_grid(4);
  const Field field = make_field("levy", box);
  Options opt = short_run();
  const Result full = mesh(box, field, opt);
  opt.quality_report = false;
  const Result lean = mesh(box, field, opt);
  CHECK(lean.report.valid);
  CHECK(lean.report.energy == full.report.energy);
  CHECK(lean.mesh.face_points == full.mesh.face_points);
  CHECK(lean.report.shape_ratio.mean == full.report.shape_ratio.mean);
  CHECK_FALSE(full.cell_data.empty());
  CHECK_FALSE(full.report.quality.empty());
  CHECK(lean.cell_data.empty());
  CHECK(lean.report.quality.empty());
}

TEST_CASE("invalid options and fields are rejected at the API boundary") {
  const Domain box = make_cube_grid(2);
  const Field iso = make_field("iso", box);
  Options opt;
  opt.seeds = 0;
  CHECK_THROWS_AS(mesh(box, iso, opt), InputError);
  opt.seeds = 100000000;
  CHECK_THROWS_AS(mesh(box, iso, opt), InputError);
  opt.seeds = 10;
  opt.solver.p = 5;
  CHECK_THROWS_AS(mesh(box, iso, opt), InputError);
  opt.solver.p = 2;
  CHECK_THROWS_WITH(parse_method("magic"), Catch::Matchers::Contains("'magic'"));
  CHECK_THROWS_AS(parse_preprocess("fill"), InputError);
  CHECK(parse_method("hierarchical") == Method::Hierarchical);
  CHECK(parse_preprocess(to_string(Preprocess::Density)) == Preprocess::Density);
  const Field negative("neg", [](const Vec3& y) { return y.x() - 0.5; },
                       [](const Vec3&) -> Mat3 { return Mat3::Identity(); },
                       [](const Vec3&) -> Vec3 { return Vec3::Ones(); });
  CHECK_THROWS_WITH(mesh(box, negative, opt), Catch::Matchers::Contains("not positive"));
  const Field nan("nan", [](const Vec3&) { return 1.0; },
                  [](const Vec3& y, int) -> Mat3 { return y.x() > 0.7 ? Mat3(Mat3::Constant(NAN)) : Mat3(Mat3::Identity()); });
  CHECK_THROWS_WITH(mesh(box, nan, opt), Catch::Matchers::Contains("not finite"));
  const Field singular("singular", [](const Vec3&) { return 1.0; },
                       [](const Vec3&, int) -> Mat3 { return Mat3::Zero(); });
  CHECK_THROWS_WITH(mesh(box, singular, opt), Catch::Matchers::Contains("singular"));
}

TEST_CASE("a field that fails only between the VOI's vertices is caught where the solver samples it") {
  // A small ball, away from every vertex and tetrahedron centroid that the
  // up-front check visits, where the field is NaN, infinite or zero.
  const Domain cube = make_cube_grid(2);
  const Vec3 c(0.41, 0.37, 0.43);
  auto bad_in_ball = [c](double value) {
    return [c, value](const Vec3& y) { return (y - c).norm() < 0.08 ? value : 1.0; };
  };
  for (const double value : {double(NAN), double(INFINITY), 0.0, -1.0}) {
    for (const char* method : {"exact", "hierarchical"}) {
      INFO(method << ", density " << value);
      Options opt;
      opt.method = parse_method(method);
      opt.seeds = 300;
      opt.hierarchical.leaf_seeds = 100;
      opt.hierarchical.depth = 3;
      opt.solver.p = 4;
      const Field f("holed", bad_in_ball(value), [](const Vec3&) -> Mat3 { return Mat3::Identity(); },
                    [](const Vec3&) -> Vec3 { return Vec3(1, 2, 3); });
      try {
        mesh(cube, f, opt);
        FAIL("no error");
      } catch (const InputError& e) {
        const std::string what = e.what();
        CHECK(what.find("field 'holed': density") != std::string::npos);
        CHECK(what.find("not positive and finite at (") != std::string::npos);
        // The point named lies in the ball.
        Vec3 y;
        REQUIRE(std::sscanf(what.c_str() + what.find(" at (") + 5, "%lf, %lf, %lf", &y.x(), &y.y(), &y.z()) == 3);
        CHECK((y - c).norm() < 0.08);
      }
    }
  }
}

namespace {

struct MethodEnergies {
  double exact, levy_liu, hierarchical;
};

// A small TC or BD by each method at the defaults: every run converged, tiles
// the VOI, and ends at its stored energy; the hierarchical energy (in the
// continuous energy, after its clip and boundary polish) is within `bound`
// times the exact method's, both averaged over the initial samplings 1 and
// the `more` given (each of which is one more run of both).
void check_methods(const std::string& domain, const std::string& field, int seeds, const MethodEnergies& stored,
                   double bound, const std::vector<std::uint64_t>& more = {}) {
  const Domain d = load_domain(domain);
  const Field f = make_field(field, d);
  auto run = [&](Method method, std::uint64_t sampling) {
    Options opt;
    opt.seeds = seeds;
    opt.solver.p = 4;
    opt.method = method;
    opt.random_seed = sampling;
    opt.quality_report = false;
    const Result r = mesh(d, f, opt);
    INFO(to_string(method) << ", sampling " << sampling << ": energy " << std::setprecision(17) << r.report.energy
                           << ", status " << to_string(r.report.status));
    CHECK(r.report.status == Termination::Converged);
    CHECK(r.report.valid);
    CHECK(r.report.cells_volume == Approx(d.volume()).epsilon(1e-9));
    return r.report.energy;
  };
  const Method methods[3] = {Method::Exact, Method::LevyLiu, Method::Hierarchical};
  const double expected[3] = {stored.exact, stored.levy_liu, stored.hierarchical};
  double energy[3];
  for (int m = 0; m < 3; ++m) {
    energy[m] = run(methods[m], 1);
    INFO(to_string(methods[m]) << std::setprecision(17) << ": energy " << energy[m]);
    // Deterministic (fixed seed, sums in seed order): only a change of
    // compiler or floating-point environment, or of the method, may move it.
    CHECK(energy[m] == Approx(expected[m]).epsilon(1e-6));
  }
  double exact = energy[0], hierarchical = energy[2];
  for (std::uint64_t sampling : more) {
    exact += run(Method::Exact, sampling);
    hierarchical += run(Method::Hierarchical, sampling);
  }
  INFO("hierarchical / exact = " << hierarchical / exact << " (over " << 1 + more.size() << " samplings)");
  CHECK(hierarchical <= bound * exact);
}

}  // namespace

TEST_CASE("regression: a small TC (constant anisotropy in the paper's torus) by each method", "[integration]") {
  // The paper's thin torus holds about four cells across its tube at N = 1000:
  // every cell is a boundary cell or next to one. The exact and Levy-Liu runs
  // sample their initial seeds in the torus's tetrahedra, the hierarchical run
  // in its bounding box; over sampling seeds 1-4 the exact energy spreads by
  // 3% (4.88e-07 to 5.04e-07), so the stored energies pin one sampling and
  // the 1% bound compares the methods on it.
  check_methods("torus:1,0.17", "constant", 1000, {4.9584015286556502e-07, 4.9584111648111974e-07, 4.9497882079831729e-07}, 1.01);
}

TEST_CASE("regression: a small BD (rotated periodic density in the box) by each method", "[integration]") {
  // The exact method's own energy spreads by 0.8% over initial samplings 1-4
  // (2.033e-08 to 2.050e-08), the hierarchical one's by 0.6%, and their ratio
  // by sampling is 1.0050, 0.9934, 0.9984 and 0.9947 (an earlier build's
  // were 1.0115, 0.9845, 0.9956 and 0.9860): one pair's ratio can be noise at
  // the 1% bound, so the energies are averaged over two samplings.
  check_methods("box", "periodic", 1000, {2.0487265049269953e-08, 2.0964548902216291e-08, 2.0636899036947745e-08}, 1.01,
                {2});
}
