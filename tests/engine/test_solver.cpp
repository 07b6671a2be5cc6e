#include <catch2/catch.hpp>

#include "cvtmesh/engine/builtin_domains.hpp"
#include "cvtmesh/engine/descent.hpp"
#include "cvtmesh/engine/error.hpp"
#include "cvtmesh/engine/energy.hpp"
#include "cvtmesh/engine/evaluation.hpp"
#include "cvtmesh/engine/sampling.hpp"
#include "cvtmesh/engine/solver.hpp"

using namespace cvtmesh;

namespace {
// Within each stage (same stage name and p), energies never increase.
void check_monotone(const std::vector<IterationRecord>& h) {
  for (std::size_t k = 1; k < h.size(); ++k)
    if (h[k].stage == h[k - 1].stage && h[k].p == h[k - 1].p) {
      INFO("iteration " << k << " (" << to_string(h[k].stage) << ", p = " << h[k].p << ")");
      CHECK(h[k].energy <= h[k - 1].energy * (1 + 1e-12));
    }
}
}  // namespace

TEST_CASE("Lloyd then L-BFGS decrease the energy monotonically, p raised progressively") {
  const Domain cube = make_cube_grid(4);
  const Field field = make_field("constant", cube);
  const Region region = Region::voi(cube);
  const auto start = sample_seeds(cube, field, 150, 23);
  SolverOptions opt;
  opt.p = 4;
  opt.lloyd_iterations = 10;
  opt.max_iterations = 30;
  const SolveResult r = optimise(start, region, field, opt);
  check_monotone(r.history);
  bool saw_p2 = false, saw_p4 = false;
  for (const auto& h : r.history) {
    saw_p2 |= h.stage == Stage::Descent && h.p == 2;
    saw_p4 |= h.stage == Stage::Descent && h.p == 4;
  }
  CHECK(saw_p2);
  CHECK(saw_p4);
  const LpEnergy e(field, 4);
  CHECK(evaluate(region, e, r.seeds).energy < evaluate(region, e, start).energy);
}

TEST_CASE("steepest descent with the preconditioner also decreases the energy") {
  const Domain cube = make_cube_grid(3);
  const Field field = make_field("radial", cube);
  SolverOptions opt;
  opt.p = 2;
  opt.lloyd_iterations = 0;
  opt.max_iterations = 15;
  opt.descent = Descent::Steepest;
  const SolveResult r = optimise(sample_seeds(cube, field, 80, 29), Region::voi(cube), field, opt);
  check_monotone(r.history);
  CHECK(r.iterations > 0);
}

TEST_CASE("a progress callback returning false stops the solve at that iteration") {
  const Domain cube = make_cube_grid(3);
  const Field field = make_field("radial", cube);
  const Region region = Region::voi(cube);
  const auto start = sample_seeds(cube, field, 80, 31);
  SolverOptions opt;
  opt.p = 4;
  opt.lloyd_iterations = 5;
  opt.max_iterations = 10;
  SECTION("during Lloyd: the seeds of three Lloyd iterations, no descent") {
    int calls = 0;
    opt.on_iteration = [&](const IterationRecord&) { return ++calls < 3; };
    const SolveResult r = optimise(start, region, field, opt);
    CHECK(r.status == Termination::Stopped);
    CHECK(std::string(to_string(r.status)) == "stopped");
    CHECK(calls == 3);
    CHECK(r.history.size() == 3);
    SolverOptions three;
    three.p = 2;
    three.lloyd_iterations = 3;
    three.max_iterations = 0;
    three.tolerance = 1e-12;
    CHECK(optimise(start, region, field, three).seeds == r.seeds);
  }
  SECTION("during the p = 2 descent: p is not raised further") {
    opt.on_iteration = [](const IterationRecord& rec) { return !(rec.stage == Stage::Descent && rec.iteration == 2); };
    const SolveResult r = optimise(start, region, field, opt);
    CHECK(r.status == Termination::Stopped);
    REQUIRE(!r.history.empty());
    CHECK(r.history.back().stage == Stage::Descent);
    CHECK(r.history.back().p == 2);
    CHECK(r.history.back().iteration == 2);
  }
}

TEST_CASE("invalid solver options are rejected") {
  SolverOptions opt;
  opt.p = 3;
  CHECK_THROWS_AS(opt.validate(), InputError);
  opt.p = 0;
  CHECK_THROWS_AS(opt.validate(), InputError);
  opt.p = 4;
  opt.tolerance = -1;
  CHECK_THROWS_AS(opt.validate(), InputError);
}

TEST_CASE("the energy test waits out a stall shorter than a quarter of the stage") {
  SolverOptions opt;  // window 10, a quarter of the stage, 1e-5 per iteration
  REQUIRE(opt.window == 10);
  REQUIRE(opt.window_fraction == 0.25);
  REQUIRE(opt.energy_tolerance == 1e-5);
  // k iterations falling by 1e-3 of the energy each, then a plateau where it
  // falls by 1e-7 each.
  auto stage = [](int k, int plateau) {
    std::vector<double> e{1.0};
    for (int i = 0; i < k; ++i) e.push_back(e.back() * (1 - 1e-3));
    for (int i = 0; i < plateau; ++i) e.push_back(e.back() * (1 - 1e-7));
    return e;
  };
  // The plateau's iterations when the test first holds (-1: never).
  auto first_stall = [](const std::vector<double>& e, int k, const SolverOptions& o) {
    for (std::size_t n = k + 2; n <= e.size(); ++n)
      if (energy_stalled({e.begin(), e.begin() + n}, o)) return static_cast<int>(n) - 1 - k;
    return -1;
  };
  SECTION("a short stage: ten iterations of stall") { CHECK(first_stall(stage(20, 40), 20, opt) == 10); }
  SECTION("a long stage: a quarter of it") {
    // Plateau from iteration 300: the window covers it entirely at 300 + p
    // once p >= ceil((300 + p) / 4), p = 100.
    CHECK(first_stall(stage(300, 150), 300, opt) == 100);
    SolverOptions tenth = opt;
    tenth.window_fraction = 0.1;  // p >= ceil((300 + p) / 10): p = 34
    CHECK(first_stall(stage(300, 150), 300, tenth) == 34);
    SolverOptions fixed = opt;
    fixed.window_fraction = 0;
    CHECK(first_stall(stage(300, 150), 300, fixed) == 10);
  }
  SECTION("steady progress never stalls") {
    const std::vector<double> e = stage(500, 0);
    for (std::size_t n = 2; n <= e.size(); ++n) CHECK_FALSE(energy_stalled({e.begin(), e.begin() + n}, opt));
  }
  opt.window_fraction = 1;
  CHECK_THROWS_AS(opt.validate(), InputError);
  opt.window_fraction = -0.1;
  CHECK_THROWS_AS(opt.validate(), InputError);
}

TEST_CASE("the displacement test waits for the seeds to rest over a window, not for one short step") {
  SolverOptions opt;  // window 10
  REQUIRE(opt.window == 10);
  const double tol = 1e-3;
  // A descent whose line search took one short step (after a small decrease
  // the first trial step is small too) and then moved on.
  std::vector<double> steps(30, 1e-2);
  steps[12] = 1e-4;
  for (std::size_t n = 1; n <= steps.size(); ++n)
    CHECK_FALSE(seeds_at_rest({steps.begin(), steps.begin() + n}, opt, tol));
  // Seeds that came to rest: the test holds at the tenth short step, not before.
  steps.assign(20, 1e-2);
  steps.insert(steps.end(), 15, 1e-5);
  int first = -1;
  for (std::size_t n = 1; n <= steps.size() && first < 0; ++n)
    if (seeds_at_rest({steps.begin(), steps.begin() + n}, opt, tol)) first = static_cast<int>(n);
  CHECK(first == 30);
  // Fewer iterations than the window: never at rest.
  CHECK_FALSE(seeds_at_rest({1e-9, 1e-9}, opt, tol));
}

TEST_CASE("seeds held by small balls come to rest against them: the descent converges, it does not fail") {
  // As in a merge: each seed may move a small fraction of the spacing. Once
  // the seeds lie on their spheres and the energy pushes them outwards, the
  // clipped direction vanishes and the line search finds no lower energy.
  // Before this was called convergence, both cases ended line_search_failed
  // (after 1 and 3 iterations).
  const Domain cube = make_cube_grid(3);
  Field field = make_field("radial", cube);
  // By cubature, as when the case was found: sampled by the tetrahedron the
  // energy test fires first at 3e-3, and the rest against the balls is
  // untested; so it does by cubature at 5e-3 and 3e-3 with the cells built
  // from their nearest seeds (whose rounding differs), not at 4e-3 or 2e-3.
  field.set_sampling(FieldSampling::Cubature);
  const Region region = Region::voi(cube);
  const LpEnergy energy(field, 4);
  for (const double fraction : {1e-2, 2e-3}) {
    std::vector<Vec3> x = sample_seeds(cube, field, 80, 37);
    const double h = std::cbrt(cube.volume() / x.size());
    Balls balls;
    balls.centre = x;
    balls.radius.assign(x.size(), fraction * h);
    SolverOptions opt;
    opt.p = 4;
    const StageResult r = descend(x, full_objective(region, energy), region.box, 4, opt, opt.tolerance * h,
                                  [](const IterationRecord&) { return true; }, &balls);
    INFO("balls of " << fraction << " of the spacing: " << r.iterations << " iterations, status "
                     << to_string(r.status));
    CHECK(r.status == Termination::Converged);
    CHECK(r.criterion == Criterion::Displacement);
    CHECK(r.final_energy < r.initial_energy);
    for (std::size_t i = 0; i < x.size(); ++i)
      CHECK((x[i] - balls.centre[i]).norm() <= balls.radius[i] * (1 + 1e-12));
  }
}

TEST_CASE("a stage stops at the first convergence test that holds, and says which") {
  const Domain cube = make_cube_grid(3);
  const Field field = make_field("radial", cube);
  const Region region = Region::voi(cube);
  const auto start = sample_seeds(cube, field, 80, 37);
  SolverOptions opt;
  opt.p = 2;
  opt.lloyd_iterations = 0;
  opt.max_iterations = 200;
  opt.gradient_tolerance = 0;
  opt.tolerance = 1e-12;
  SECTION("energy: a loose tolerance stops after one window") {
    opt.energy_tolerance = 1.0;
    const SolveResult r = optimise(start, region, field, opt);
    REQUIRE(r.stages.size() == 1);
    CHECK(r.status == Termination::Converged);
    CHECK(r.stages[0].criterion == Criterion::Energy);
    CHECK(r.stages[0].iterations == opt.window);
  }
  SECTION("gradient: a tolerance of 1 stops once the gradient has shrunk") {
    opt.energy_tolerance = 0;
    opt.gradient_tolerance = 1.0;
    const SolveResult r = optimise(start, region, field, opt);
    CHECK(r.stages[0].criterion == Criterion::Gradient);
    CHECK(r.history.back().grad_norm <= r.history.front().grad_norm * 1.0 + 1e-300);
    CHECK(r.stages[0].iterations < opt.max_iterations);
  }
  SECTION("displacement: a tolerance larger than any step stops after one window") {
    opt.energy_tolerance = 0;
    opt.tolerance = 1e6;
    const SolveResult r = optimise(start, region, field, opt);
    CHECK(r.stages[0].criterion == Criterion::Displacement);
    CHECK(r.stages[0].iterations == opt.window);
  }
  SECTION("no test enabled: the cap ends the stage") {
    opt.energy_tolerance = 0;
    opt.max_iterations = 5;
    const SolveResult r = optimise(start, region, field, opt);
    CHECK(r.status == Termination::MaxIterations);
    CHECK(r.stages[0].criterion == Criterion::None);
    CHECK(r.iterations == 5);
  }
}

TEST_CASE("at the defaults every descent stage converges before its cap") {
  const Domain cube = make_cube_grid(3);
  for (const char* spec : {"iso", "constant", "periodic"}) {
    const Field field = make_field(spec, cube);
    SolverOptions opt;
    opt.p = 4;
    const SolveResult r = optimise(sample_seeds(cube, field, 200, 41), Region::voi(cube), field, opt);
    INFO(spec);
    CHECK(r.status == Termination::Converged);
    REQUIRE(r.stages.size() == 3);  // Lloyd, p = 2, p = 4
    CHECK(r.stages[0].stage == Stage::Lloyd);  // a warm start: it may use its whole budget
    for (std::size_t k = 1; k < r.stages.size(); ++k) {
      CHECK(r.stages[k].status == Termination::Converged);
      CHECK(r.stages[k].criterion != Criterion::None);
      CHECK(r.stages[k].iterations < opt.max_iterations);
    }
  }
}

TEST_CASE("a deadline ends the solve with status time_limit and the seeds reached") {
  const Domain cube = make_cube_grid(3);
  const Field field = make_field("radial", cube);
  SolverOptions opt;
  opt.p = 4;
  opt.deadline = std::chrono::steady_clock::now();  // already past: one iteration, then stop
  const SolveResult r = optimise(sample_seeds(cube, field, 80, 47), Region::voi(cube), field, opt);
  CHECK(r.status == Termination::TimeLimit);
  CHECK(std::string(to_string(r.status)) == "time_limit");
  CHECK(r.iterations == 1);
  CHECK(r.seeds.size() == 80);
}
