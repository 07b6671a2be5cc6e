#include <catch2/catch.hpp>
#include <atomic>
#include <functional>
#include <random>
#include <set>

#include "cvtmesh/cvtmesh.hpp"
#include "cvtmesh/engine/builtin_domains.hpp"
#include "cvtmesh/engine/delaunay.hpp"
#include "cvtmesh/engine/energy.hpp"
#include "cvtmesh/engine/evaluation.hpp"
#include "cvtmesh/engine/levy_liu.hpp"
#include "cvtmesh/engine/parallel.hpp"
#include "cvtmesh/engine/rvd.hpp"
#include "cvtmesh/engine/sampling.hpp"
#include "cvtmesh/merge/boundary_polish.hpp"
#include "cvtmesh/merge/density_falloff.hpp"
#include "cvtmesh/merge/hierarchy.hpp"
#include "cvtmesh/merge/junction.hpp"
#include "cvtmesh/merge/merge.hpp"
#include "cvtmesh/merge/restricted_energy.hpp"
#include "cvtmesh/merge/voi_reach.hpp"
#include "cvtmesh/postprocess/conformity.hpp"
#include "support/thread_runs.hpp"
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

// A small hierarchical run: N seeds, leaves of about leaf seeds, few iterations.
Options hierarchical(int seeds, int leaf, int depth, int p) {
  Options opt;
  opt.method = Method::Hierarchical;
  opt.seeds = seeds;
  opt.hierarchical.leaf_seeds = leaf;
  opt.hierarchical.depth = depth;
  opt.solver.p = p;
  opt.solver.max_iterations = 8;
  opt.solver.lloyd_iterations = 5;
  opt.hierarchical.merge.max_iterations = 8;
  return opt;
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

TEST_CASE("the gradient of the restricted energy (eq. 9) matches central differences, linear and periodic fields") {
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

TEST_CASE("a merge band of two rings lowers the energy more and leaves cells beyond its V1 unchanged") {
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

TEST_CASE("the hierarchical method gives the same mesh for 1 and 2 threads") {
  const Domain box = load_domain("box");
  const Field field = make_field("levy", box);
  const Options opt = hierarchical(400, 100, 3, 4);
  const auto [one, two] = test::run_on_one_and_two_threads(box, field, opt);
  CHECK(one.report.valid);
  CHECK(one.report.leaves == 4);
  CHECK(one.report.merges == 3);
  // The report counts the leaves' and the merges' work: each leaf runs Lloyd
  // and both descent stages, each merge its round, with at least one
  // evaluation per iteration; the total adds the final evaluation.
  const Report& r = one.report;
  const int leaf_cap = 4 * (opt.solver.lloyd_iterations + 2 * opt.solver.max_iterations);
  CHECK(r.leaf_iterations > 0);
  CHECK(r.leaf_iterations <= leaf_cap);
  CHECK(r.leaf_evaluations >= r.leaf_iterations);
  CHECK(r.merge_iterations > 0);
  CHECK(r.merge_iterations <= 3 * opt.hierarchical.merge.max_iterations);
  CHECK(r.merge_evaluations > r.merge_iterations);
  CHECK(r.iterations == r.leaf_iterations + r.merge_iterations);
  CHECK(r.evaluations == r.leaf_evaluations + r.merge_evaluations + 1);
  REQUIRE(one.seeds.size() == two.seeds.size());
  for (std::size_t i = 0; i < one.seeds.size(); ++i) CHECK(one.seeds[i] == two.seeds[i]);
  CHECK(one.mesh.face_points == two.mesh.face_points);
}

TEST_CASE("a hierarchical mesh of the torus tiles it after the clip") {
  const Domain torus = load_domain("torus");
  const Options opt = hierarchical(500, 150, 4, 4);
  const Result r = mesh(torus, make_field("radial", torus), opt);
  CHECK(r.report.valid);
  CHECK(r.report.cells_volume == Approx(torus.volume()).epsilon(1e-9));
  CHECK(r.report.bounding_box_seeds > 500);  // pre-processing filled the box
  // The seeds that keep the most of their cells in the torus, N of them.
  CHECK(r.report.cells == 500);
  CHECK(r.report.removed_seeds == r.report.bounding_box_seeds - 500);
}

TEST_CASE("the density fall-off is 1 in the VOI and decays outside it") {
  const Domain torus = load_domain("torus");
  const Field iso = make_field("iso", torus);
  const Field f = density_falloff(iso, falloff_factor(torus, 0.1));
  CHECK(f.density(Vec3(1, 0, 0)) == Approx(1.0).epsilon(0.02));       // on the core circle
  CHECK(f.density(Vec3(0, 0, 0)) < 1e-2);                             // in the hole, 0.6 from the surface
  // 0.06 and 0.4 outside the tube (inside the bounding box, where the table lives).
  const double near = f.density(Vec3(1.3, 0, 0.35)), far = f.density(Vec3(0.2, 0, 0));
  CHECK(near < 1.0);
  CHECK(near > far);
  CHECK(far > 0);
  // M follows rho^(1/p) (eq. 10).
  CHECK(f.sample(Vec3(0, 0, 0), 2).M(0, 0) == Approx(std::sqrt(f.density(Vec3(0, 0, 0)))).epsilon(1e-9));
}

TEST_CASE("hierarchical meshes with each pre-processing tile the torus") {
  const Domain torus = load_domain("torus");
  for (const char* pre : {"density", "none"}) {
    Options opt = hierarchical(400, 150, 3, 2);
    opt.hierarchical.preprocess = parse_preprocess(pre);
    const Result r = mesh(torus, make_field("iso", torus), opt);
    INFO(pre);
    CHECK(r.report.valid);
    CHECK(r.report.cells_volume == Approx(torus.volume()).epsilon(1e-9));
  }
}

TEST_CASE("no seed is lost on the flat box of Fig. 5: every seed keeps its cell") {
  // Before the per-seed trust region of the descent, a few leaf seeds jumped
  // out of their box here, their cells vanished and the mesh had 997 cells.
  const Domain flat = load_domain("box:0,0,0,1,1,0.125");
  Options opt;
  opt.seeds = 1000;
  opt.solver.p = 4;
  opt.method = Method::Hierarchical;
  opt.hierarchical.depth = 2;
  opt.hierarchical.leaf_seeds = 1;
  opt.hierarchical.preprocess = Preprocess::None;
  const Result r = mesh(flat, make_field("constant", flat), opt);
  CHECK(r.report.removed_seeds == 0);
  CHECK(r.report.cells == 1000);
  CHECK(r.report.valid);
}

TEST_CASE("a VOI that fills its bounding box gets exactly N seeds: none dropped, no boundary polish") {
  // BD's box at the default pre-processing (IV-D3 (b), fill the box outside
  // the VOI): there is no outside, so no seed is added, dropped or polished.
  const Domain box = load_domain("box");
  const Options opt = hierarchical(600, 200, 2, 4);
  REQUIRE(opt.hierarchical.preprocess == Preprocess::Seeds);
  const Result r = mesh(box, make_field("periodic", box), opt);
  CHECK(r.report.bounding_box_seeds == 600);
  CHECK(r.report.removed_seeds == 0);
  CHECK(r.report.polish_seeds == 0);
  for (const auto& [status, n] : r.report.leaf_status) CHECK(status != "outside_voi");
  CHECK(r.report.cells == 600);
  CHECK(r.report.valid);
  CHECK(r.report.cells_volume == Approx(box.volume()).epsilon(1e-9));
}

TEST_CASE("hierarchical: leaves and merges stop by the convergence tests and are counted by status") {
  const Domain box = load_domain("box");
  const Field field = make_field("constant", box);
  Options opt;
  opt.method = Method::Hierarchical;
  opt.seeds = 400;
  opt.hierarchical.leaf_seeds = 100;
  opt.hierarchical.depth = 3;
  opt.solver.p = 4;
  const Result r = mesh(box, field, opt);
  CHECK(r.report.valid);
  int leaves = 0, merges = 0, converged = 0;
  for (const auto& [status, n] : r.report.leaf_status) leaves += n, converged += status == "converged" ? n : 0;
  for (const auto& [status, n] : r.report.merge_status) merges += n, converged += status == "converged" ? n : 0;
  CHECK(leaves == r.report.leaves);
  CHECK(merges == r.report.merges);
  CHECK(r.report.status == (converged == leaves + merges ? Termination::Converged : r.report.status));
  // Leaves converge before their caps at the defaults.
  CHECK(r.report.leaf_status.size() == 1);
  CHECK(r.report.leaf_status[0].first == "converged");
  const std::string json = report_json(r.report);
  CHECK(json.find("\"leaf_status\"") != std::string::npos);
  CHECK(json.find("\"merge_status\"") != std::string::npos);
}

TEST_CASE("a time limit ends either method with status time_limit and a valid mesh") {
  const Domain box = load_domain("box");
  const Field field = make_field("radial", box);
  for (const char* method : {"exact", "hierarchical"}) {
    Options opt;
    opt.method = parse_method(method);
    opt.seeds = 400;
    opt.hierarchical.leaf_seeds = 100;
    opt.hierarchical.depth = 3;
    opt.solver.p = 4;
    opt.time_limit = 1e-6;
    const Result r = mesh(box, field, opt);
    INFO(method);
    CHECK(r.report.status == Termination::TimeLimit);
    CHECK(r.report.valid);
  }
}

TEST_CASE("both methods report progress, and stop when the callback says so") {
  const Domain box = load_domain("box");
  const Field field = make_field("radial", box);
  Options opt;
  opt.seeds = 600;
  opt.hierarchical.leaf_seeds = 100;
  opt.hierarchical.depth = 4;
  opt.solver.p = 4;
  SECTION("hierarchical: every leaf and merge, in order, with an estimate of the time left") {
    opt.method = Method::Hierarchical;
    std::vector<HierarchyProgress> seen;
    std::vector<double> remaining;
    opt.on_progress = [&](const Progress& p) {
      REQUIRE(p.hierarchy);
      CHECK(p.iteration == nullptr);
      seen.push_back(*p.hierarchy);
      remaining.push_back(p.remaining_seconds);
      return true;
    };
    const Result r = mesh(box, field, opt);
    REQUIRE(r.report.leaves >= 4);
    REQUIRE(seen.size() == static_cast<std::size_t>(r.report.leaves + r.report.merges));
    CHECK(seen.back().leaves_done == r.report.leaves);
    CHECK(seen.back().merges_done == r.report.merges);
    CHECK(std::string(seen.back().finished) == "merge");  // the root's merge ends last
    for (std::size_t k = 0; k < seen.size(); ++k) {
      CHECK(seen[k].leaves == r.report.leaves);
      CHECK(seen[k].merges == r.report.merges);
      CHECK(seen[k].leaves_done + seen[k].merges_done == static_cast<int>(k) + 1);
      CHECK(remaining[k] >= 0);  // a leaf has ended before any report
      if (k) CHECK(seen[k].seconds >= seen[k - 1].seconds);
    }
    CHECK(remaining.back() == Approx(0).margin(1e-9));
    CHECK(r.report.status == Termination::Converged);
  }
  SECTION("hierarchical: stopped after the first leaf") {
    opt.method = Method::Hierarchical;
    int calls = 0;
    opt.on_progress = [&](const Progress&) { return ++calls < 1; };
    const Result r = mesh(box, field, opt);
    CHECK(r.report.status == Termination::Stopped);
    CHECK(r.report.valid);
    // The leaves running when the stop came, or not started by then, and the
    // merges after it end stopped (how many depends on the threads).
    int stopped = 0;
    for (const auto& tally : {r.report.leaf_status, r.report.merge_status})
      for (const auto& [status, n] : tally)
        if (status == "stopped") stopped += n;
    CHECK(stopped >= r.report.merges);
  }
  SECTION("exact: every accepted iteration; stopped at the fifth") {
    int calls = 0;
    opt.on_progress = [&](const Progress& p) {
      REQUIRE(p.iteration);
      CHECK(p.hierarchy == nullptr);
      CHECK(p.energy == p.iteration->energy);
      return ++calls < 5;
    };
    const Result r = mesh(box, field, opt);
    CHECK(calls == 5);
    CHECK(r.report.status == Termination::Stopped);
    CHECK(r.report.valid);
  }
}

namespace {

// The Lp-CVT model, counting what the optimisation asks of it.
class CountingModel : public EnergyModel {
 public:
  explicit CountingModel(const Field& field) : inner_(field) {}
  std::string name() const override { return "counting"; }
  std::unique_ptr<CellEnergy> lloyd() const override {
    ++lloyd_calls;
    return std::make_unique<Counted>(inner_.lloyd(), cells);
  }
  std::optional<Mat3> lloyd_metric(const Region& region) const override { return inner_.lloyd_metric(region); }
  mutable std::atomic<int> stage_calls{0}, lloyd_calls{0};
  mutable std::atomic<long> cells{0};

 protected:
  std::unique_ptr<CellEnergy> make(int p, Derivatives d, Moments m) const override {
    ++stage_calls;
    return std::make_unique<Counted>(inner_.at(p, d, m), cells);
  }

 private:
  struct Counted : CellEnergy {
    Counted(std::unique_ptr<CellEnergy> e, std::atomic<long>& n) : energy(std::move(e)), count(n) {}
    Cutting cutting() const override { return energy->cutting(); }
    CellIntegrals integrate(int i, const std::vector<Vec3>& seeds, const std::vector<ConvexCell>& pieces,
                            const Neighbours& neighbours, Vec3* cross) const override {
      ++count;
      return energy->integrate(i, seeds, pieces, neighbours, cross);
    }
    std::unique_ptr<CellEnergy> energy;
    std::atomic<long>& count;
  };
  LpModel inner_;
};

}  // namespace

TEST_CASE("the hierarchy's leaves and merges run the energy they are given") {
  const Box box;
  const Field field = make_field("constant", make_cube_grid(1));
  HierarchyOptions h;
  h.split.max_depth = 3;
  h.split.leaf_seeds = 150;
  h.split.p = 4;
  h.solver.p = 4;
  h.solver.lloyd_iterations = 3;
  h.solver.max_iterations = 5;
  const CountingModel counting(field);
  const HierarchyResult a = optimise_hierarchy(box, field, counting, 600, h);
  const HierarchyResult b = optimise_hierarchy(box, field, LpModel(field), 600, h);
  CHECK(a.seeds == b.seeds);
  // Each leaf: one Lloyd energy and one energy per p (2 and 4); each merge: one at p = 4.
  CHECK(counting.lloyd_calls == a.report.leaves);
  CHECK(counting.stage_calls == 2 * a.report.leaves + a.report.merges);
  CHECK(a.report.leaves == 4);
  CHECK(counting.cells > 0);
}

// The seeds of each leaf in the hierarchy's result: leaves in depth-first
// order, child 0 first (merges keep their children's seeds in place).
std::vector<std::pair<int, int>> leaf_ranges(const KdTree& tree) {
  std::vector<std::pair<int, int>> range(tree.node.size(), {-1, -1});
  int next = 0;
  std::function<void(int)> visit = [&](int n) {
    const KdNode& nd = tree.node[n];
    if (!nd.leaf()) return visit(nd.child[0]), visit(nd.child[1]);
    range[n] = {next, next + nd.seeds};
    next += nd.seeds;
  };
  visit(0);
  return range;
}

TEST_CASE("nodes out of the VOI's reach are left out, and none of their seeds gets a cell in the VOI") {
  // TC's torus fills less than a third of its box; small leaves put many
  // entirely in the hole or the corners.
  const Domain torus = load_domain("torus:1,0.17");
  const Field field = make_field("constant", torus);
  HierarchyOptions h;
  h.split.max_depth = 8;
  h.split.leaf_seeds = 40;
  h.split.p = h.solver.p = 4;
  h.solver.lloyd_iterations = 5;
  h.solver.max_iterations = 8;
  h.merge.max_iterations = 8;
  h.reaches_voi = [&](const KdNode& node, const Box& part) { return reaches_voi(torus, field, 4, node, part); };
  const HierarchyResult hr = optimise_hierarchy(torus.bounding_box(), field, LpModel(field), 10000, h);
  const HierarchyReport& r = hr.report;
  REQUIRE(r.outside_leaves > 0);
  REQUIRE(r.outside_leaves < r.leaves);
  CHECK(r.outside_merges > 0);
  CHECK(r.outside_merges < r.merges);
  const auto range = leaf_ranges(hr.tree);
  // Outside leaves keep their samples where no merge near the VOI moved
  // them; optimised leaves move every seed.
  int kept_outside = 0, seeds_outside = 0, kept_inside = 0;
  for (std::size_t n = 0; n < hr.tree.node.size(); ++n) {
    const KdNode& nd = hr.tree.node[n];
    if (!nd.leaf()) continue;
    const std::vector<Vec3> sample = sample_seeds(nd.box, field, nd.seeds, h.seed + n);
    int kept = 0;
    for (int i = 0; i < nd.seeds; ++i) kept += hr.seeds[range[n].first + i] == sample[i];
    (r.outside[n] ? kept_outside : kept_inside) += kept;
    if (r.outside[n]) seeds_outside += nd.seeds;
  }
  CHECK(kept_inside == 0);
  CHECK(kept_outside > seeds_outside / 2);
  // The margin is wide enough: no seed of a leaf left out has a cell in the
  // torus, so the clip drops them all and the mesh is made of optimised seeds.
  const RestrictedDiagram rvd(Region::voi(torus), hr.seeds);
  std::vector<ConvexCell> pieces;
  int in_voi = 0;
  for (std::size_t n = 0; n < hr.tree.node.size(); ++n) {
    if (!hr.tree.node[n].leaf() || !r.outside[n]) continue;
    for (int i = range[n].first; i < range[n].second; ++i) {
      rvd.cell(i, pieces);
      in_voi += !pieces.empty();
    }
  }
  CHECK(in_voi == 0);
}

TEST_CASE("a hierarchical run counts the nodes out of the VOI's reach apart in its report") {
  const Domain torus = load_domain("torus:1,0.17");
  const Options opt = hierarchical(3000, 40, 8, 4);
  const Result r = mesh(torus, make_field("constant", torus), opt);
  auto outside = [](const std::vector<std::pair<std::string, int>>& tally) {
    for (const auto& [status, n] : tally)
      if (status == "outside_voi") return n;
    return 0;
  };
  CHECK(outside(r.report.leaf_status) > 0);
  CHECK(outside(r.report.merge_status) > 0);
  CHECK(r.report.valid);
  CHECK(r.report.cells == 3000);
  CHECK(r.report.cells_volume == Approx(torus.volume()).epsilon(1e-9));
  const std::string json = report_json(r.report);
  CHECK(json.find("\"outside_voi\"") != std::string::npos);
}

TEST_CASE("the Levy-Liu energy is refused by the hierarchy, whose leaves are boxes") {
  const Domain cube = make_cube_grid(2);
  const Field field = make_field("radial", cube);
  CHECK_THROWS_AS(optimise_hierarchy(Box{}, field, LevyLiuModel(field, cube), 100, HierarchyOptions{}), InputError);
}

TEST_CASE("the boundary polish: its gradient matches central differences, it lowers the energy, interior seeds stay") {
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
