// Merging two children (IV-D2): junctions and their bands, the restricted
// energy of eq. (9) and its gradient, the merge itself, and the boundary polish.
#include <catch2/catch.hpp>
#include <random>
#include <set>

#include "cvtmesh/cvtmesh.hpp"
#include "cvtmesh/engine/builtin_domains.hpp"
#include "cvtmesh/engine/delaunay.hpp"
#include "cvtmesh/engine/energy.hpp"
#include "cvtmesh/engine/evaluation.hpp"
#include "cvtmesh/engine/parallel.hpp"
#include "cvtmesh/engine/rvd.hpp"
#include "cvtmesh/engine/sampling.hpp"
#include "cvtmesh/merge/boundary_polish.hpp"
#include "cvtmesh/merge/junction.hpp"
#include "cvtmesh/merge/merge.hpp"
#include "cvtmesh/merge/restricted_energy.hpp"
#include "cvtmesh/postprocess/conformity.hpp"
#include "support/linear_field.hpp"

using namespace cvtmesh;
using cvtmesh::test::linear_field;

namespace {

std::vector<Vec3> random_seeds(int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.02, 0.98);
  std::vector<Vec3> s(n);
  for (auto& x : s) x = Vec3(u(rng), u(rng), u(rng));
  return s;
}

std::vector<double> cell_volumes(const Box& box, const std::vector<Vec3>& seeds) {
  const RestrictedDiagram rvd(Region::of_box(box), seeds);
  std::vector<double> v(seeds.size());
  std::vector<ConvexCell> pieces;
  for (int i = 0; i < rvd.size(); ++i) {
    rvd.cell(i, pieces);
    v[i] = pieces.empty() ? 0.0 : pieces[0].volume();
  }
  return v;
}

// A bar along the cut's axis (x = 1) and its two halves optimised apart, then
// concatenated: most cells lie beyond V1, even beyond a band of two rings.
struct Children {
  Box box;
  double cut = 1;
  Field field = make_field("constant", make_cube_grid(1));
  SolverOptions solver;
  std::vector<Vec3> seeds;
  Children() {
    box.hi = Vec3(2, 0.5, 0.5);
    Box left = box, right = box;
    left.hi.x() = cut;
    right.lo.x() = cut;
    solver.p = 4;
    solver.max_iterations = 10;
    seeds = optimise(sample_seeds(left, field, 800, 1), Region::of_box(left), field, solver).seeds;
    const auto r = optimise(sample_seeds(right, field, 800, 2), Region::of_box(right), field, solver).seeds;
    seeds.insert(seeds.end(), r.begin(), r.end());
  }
};

// Checks that the seeds and cells beyond the junction's V-bar and V1 are as
// they were; returns how many there are.
int check_unchanged_beyond_v1(const Children& c, const Junction& j, const std::vector<Vec3>& merged) {
  std::set<int> near(j.moving.begin(), j.moving.end());
  near.insert(j.ring1.begin(), j.ring1.end());
  const std::vector<double> before = cell_volumes(c.box, c.seeds), after = cell_volumes(c.box, merged);
  int far = 0;
  for (std::size_t i = 0; i < c.seeds.size(); ++i) {
    if (near.count(static_cast<int>(i))) continue;
    ++far;
    CHECK(merged[i] == c.seeds[i]);
    CHECK(after[i] == Approx(before[i]).epsilon(1e-12));
  }
  return far;
}

}  // namespace

TEST_CASE("junction seeds are those whose cells touch the cutting plane") {
  const Box box;
  const auto seeds = random_seeds(300, 5);
  const Junction j = find_junction(box, seeds, 0, 0.5);
  REQUIRE(!j.moving.empty());
  const double h = std::cbrt(1.0 / 300);
  for (int i : j.moving) CHECK(std::abs(seeds[i].x() - 0.5) < 3 * h);
  std::set<int> all(j.moving.begin(), j.moving.end());
  for (int i : j.ring1) CHECK(all.insert(i).second);
  for (int i : j.ring2) CHECK(all.insert(i).second);
  for (double r : j.ball_radius) CHECK(r >= 0);
}

TEST_CASE("a junction band grows V-bar by whole Delaunay rings and frees the seeds inside it") {
  const Box box;
  const auto seeds = random_seeds(2000, 5);
  const Junction plain = find_junction(box, seeds, 0, 0.5);
  const Junction band = find_junction(box, seeds, 0, 0.5, 2);
  const std::set<int> moving(band.moving.begin(), band.moving.end());
  CHECK(std::is_sorted(band.moving.begin(), band.moving.end()));
  CHECK(moving.size() == band.moving.size());
  // V-bar and its first ring (the plain junction's V1) are all in the band.
  for (int i : plain.moving) CHECK(moving.count(i));
  for (int i : plain.ring1) CHECK(moving.count(i));
  CHECK(band.moving.size() > plain.moving.size() + plain.ring1.size());
  std::set<int> all = moving;
  for (int i : band.ring1) CHECK(all.insert(i).second);
  for (int i : band.ring2) CHECK(all.insert(i).second);
  // Seeds two rings inside the band meet no fixed tetrahedron: their ball is the box.
  int free = 0, bound = 0;
  for (double r : band.ball_radius) (r == box.diagonal() ? free : bound) += 1;
  CHECK(free > 0);
  CHECK(bound > 0);
}

TEST_CASE("the junction and its balls do not depend on the thread count where the triangulation is built in parallel") {
  // 25,000 seeds: CGAL inserts them concurrently on two threads, which leaves
  // the tetrahedra and their corners in an order that varies from run to run;
  // the balls' radii come from circumspheres of those tetrahedra.
  const Box box;
  const auto seeds = random_seeds(25000, 13);
  Junction one;
  {
    ThreadLimit limit(1);
    one = find_junction(box, seeds, 0, 0.5);
  }
  REQUIRE(!one.moving.empty());
  ThreadLimit limit(2);
  const ThreadCensus census;
  for (int run = 0; run < 3; ++run) {
    const Junction two = find_junction(box, seeds, 0, 0.5);
    CHECK(two.moving == one.moving);
    CHECK(two.ring1 == one.ring1);
    CHECK(two.ring2 == one.ring2);
    CHECK(two.ball_radius == one.ball_radius);
  }
  const Triangulation t1 = [&] {
    ThreadLimit single(1);
    return delaunay_triangulation(seeds);
  }();
  CHECK(delaunay_triangulation(seeds).tetrahedra == t1.tetrahedra);
  INFO("threads that ran the 2-thread junctions: " << census.threads() << " (the test needs two cores)");
  CHECK(census.threads() >= 2);
}

TEST_CASE("the gradient of the restricted energy (eq. 9) matches central differences, linear and periodic fields", "[integration]") {
  const Box box;
  const auto seeds = random_seeds(150, 7);
  const Junction j = find_junction(box, seeds, 1, 0.5);
  const Field linear = linear_field(), periodic = make_field("periodic", make_cube_grid(1));
  for (const Field* field : {&linear, &periodic}) {
    for (int p : {2, 4}) {
      const LpEnergy energy(*field, p, field == &linear ? p : 1);
      const double h = std::cbrt(1.0 / 150);
      const RestrictedEnergy f(box, energy, seeds, j, 50.0, h);
      std::vector<Vec3> x = f.initial();
      // Push a few junction seeds out of their balls so that the penalties act.
      for (std::size_t m = 0; m < x.size(); m += 4) x[m] += Vec3(0.3, -0.2, 0.25) * (j.ball_radius[m] + 0.05 * h);
      const Evaluation ev = f(x);
      double scale = 0;
      for (const Vec3& g : ev.gradient) scale = std::max(scale, g.cwiseAbs().maxCoeff());
      const double step = 1e-6;
      for (std::size_t m = 0; m < x.size(); m += 3)
        for (int c = 0; c < 3; ++c) {
          std::vector<Vec3> xp = x, xm = x;
          xp[m][c] += step;
          xm[m][c] -= step;
          const double fd = (f(xp).energy - f(xm).energy) / (2 * step);
          INFO(field->name() << ", p = " << p << ", junction seed " << m << ", coordinate " << c);
          CHECK(std::abs(fd - ev.gradient[m][c]) <= 1e-5 * scale);
        }
    }
  }
}

TEST_CASE("a merge lowers the restricted energy and leaves cells beyond V1 unchanged") {
  const Children c;
  const Junction j = find_junction(c.box, c.seeds, 0, c.cut);
  std::vector<Vec3> merged = c.seeds;
  const MergeReport rep = merge_children(c.box, 0, c.cut, LpModel(c.field), merged, c.solver, MergeOptions{});
  CHECK(rep.junction_seeds == static_cast<int>(j.moving.size()));
  CHECK(rep.energy_after < rep.energy_before);
  int moved = 0;
  for (int i : j.moving) moved += merged[i] != c.seeds[i];
  CHECK(moved > 0);
  CHECK(check_unchanged_beyond_v1(c, j, merged) > 1000);

  // Several rounds, each with its own junction: still only cells near the cut change.
  std::vector<Vec3> rounds = c.seeds;
  MergeOptions three_rounds;
  three_rounds.rounds = 3;
  merge_children(c.box, 0, c.cut, LpModel(c.field), rounds, c.solver, three_rounds);
  const LpEnergy lp(c.field, 4);
  CHECK(evaluate(Region::of_box(c.box), lp, rounds).energy < evaluate(Region::of_box(c.box), lp, merged).energy);
  const std::vector<double> before = cell_volumes(c.box, c.seeds), after3 = cell_volumes(c.box, rounds);
  const double h = std::cbrt(c.box.volume() / c.seeds.size());
  for (std::size_t i = 0; i < c.seeds.size(); ++i)
    if (std::abs(c.seeds[i].x() - c.cut) > 4 * h) CHECK(after3[i] == Approx(before[i]).epsilon(1e-12));
}

TEST_CASE("a merge band of two rings lowers the energy more and leaves cells beyond its V1 unchanged", "[integration]") {
  const Children c;
  std::vector<Vec3> merged = c.seeds, banded = c.seeds;
  const MergeReport rep = merge_children(c.box, 0, c.cut, LpModel(c.field), merged, c.solver, MergeOptions{});
  MergeOptions two_rings;
  two_rings.band = 2;
  const MergeReport band = merge_children(c.box, 0, c.cut, LpModel(c.field), banded, c.solver, two_rings);
  const Junction jb = find_junction(c.box, c.seeds, 0, c.cut, 2);
  CHECK(band.junction_seeds == static_cast<int>(jb.moving.size()));
  CHECK(band.energy_after < rep.energy_after + (band.energy_before - rep.energy_before));
  const LpEnergy lp(c.field, 4);
  CHECK(evaluate(Region::of_box(c.box), lp, banded).energy < evaluate(Region::of_box(c.box), lp, merged).energy);
  CHECK(check_unchanged_beyond_v1(c, jb, banded) > 300);
}

TEST_CASE("the boundary polish: its gradient matches central differences, it lowers the energy, interior seeds stay", "[integration]") {
  const Domain torus = load_domain("torus");
  const Region region = Region::voi(torus);
  for (const char* spec : {"constant", "radial"}) {
    const Field field = make_field(spec, torus);
    const std::vector<Vec3> seeds = sample_seeds(torus, field, 1200, 13);
    const std::vector<int> moving = boundary_seeds(torus, seeds);
    REQUIRE(!moving.empty());
    REQUIRE(moving.size() < seeds.size());
    const LpEnergy energy(field, 4);
    const Objective f = boundary_objective(torus, energy, seeds, moving);
    std::vector<Vec3> x;
    for (int i : moving) x.push_back(seeds[i]);
    const Evaluation ev = f(x);
    double scale = 0;
    for (const Vec3& g : ev.gradient) scale = std::max(scale, g.cwiseAbs().maxCoeff());
    const double h = 1e-6 * std::cbrt(torus.volume() / seeds.size());
    // The radial field is integrated by cubature on the torus's boundary pieces: a few seeds only.
    const std::size_t stride = std::string(spec) == "radial" ? x.size() / 2 : 97;
    for (std::size_t m = 0; m < x.size(); m += stride)
      for (int j = 0; j < 3; ++j) {
        std::vector<Vec3> a = x, b = x;
        a[m][j] += h;
        b[m][j] -= h;
        const double fd = (f(a).energy - f(b).energy) / (2 * h);
        INFO(spec << ", moving seed " << m << ", coordinate " << j << ": fd " << fd << ", gradient " << ev.gradient[m][j]);
        CHECK(std::abs(fd - ev.gradient[m][j]) <= 1e-5 * std::max(std::abs(ev.gradient[m][j]), 1e-3 * scale));
      }
    SolverOptions solver;
    solver.p = 4;
    solver.max_iterations = 8;
    std::vector<Vec3> polished = seeds;
    const PolishReport rep = polish_boundary(torus, LpModel(field), polished, solver);
    CHECK(rep.moving_seeds == static_cast<int>(moving.size()));
    CHECK(rep.energy_after < rep.energy_before);
    // The whole energy falls by as much: only the summed cells change.
    const double before = evaluate(region, energy, seeds).energy, after = evaluate(region, energy, polished).energy;
    CHECK(before - after == Approx(rep.energy_before - rep.energy_after).epsilon(1e-6));
    std::vector<char> moves(seeds.size(), 0);
    for (int i : moving) moves[i] = 1;
    for (std::size_t i = 0; i < seeds.size(); ++i)
      if (!moves[i]) CHECK(polished[i] == seeds[i]);
  }
}
