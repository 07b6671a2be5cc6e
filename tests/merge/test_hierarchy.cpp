// The hierarchical method (IV-D) as a whole: the kd-tree's leaves and merges
// run together, the clip, the pre-processings, statuses, progress and stops.
#include <catch2/catch.hpp>
#include <atomic>
#include <functional>

#include "cvtmesh/cvtmesh.hpp"
#include "cvtmesh/engine/builtin_domains.hpp"
#include "cvtmesh/engine/energy.hpp"
#include "cvtmesh/engine/levy_liu.hpp"
#include "cvtmesh/engine/rvd.hpp"
#include "cvtmesh/engine/sampling.hpp"
#include "cvtmesh/merge/density_falloff.hpp"
#include "cvtmesh/merge/hierarchy.hpp"
#include "cvtmesh/merge/voi_reach.hpp"
#include "support/thread_runs.hpp"

using namespace cvtmesh;

namespace {

// A hierarchical run at the solver's defaults (its convergence tests, not
// caps, end each stage): N seeds, leaves of about leaf seeds.
Options hierarchical_at_defaults(int seeds, int leaf, int depth, int p) {
  Options opt;
  opt.method = Method::Hierarchical;
  opt.seeds = seeds;
  opt.hierarchical.leaf_seeds = leaf;
  opt.hierarchical.depth = depth;
  opt.solver.p = p;
  return opt;
}

// The same with few iterations.
Options hierarchical(int seeds, int leaf, int depth, int p) {
  Options opt = hierarchical_at_defaults(seeds, leaf, depth, p);
  opt.solver.max_iterations = 8;
  opt.solver.lloyd_iterations = 5;
  opt.hierarchical.merge.max_iterations = 8;
  return opt;
}

}  // namespace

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

TEST_CASE("a hierarchical mesh of the torus tiles it after the clip", "[integration]") {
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

TEST_CASE("hierarchical meshes with each pre-processing tile the torus", "[integration]") {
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
  const Result r = mesh(box, field, hierarchical_at_defaults(400, 100, 3, 4));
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

TEST_CASE("a radial field's leaves converge where their seeds come to lie on a common sphere") {
  // One leaf of this run (its box's edge on the frame's singular line) was
  // once driven to five seeds on a sphere to 4e-11, where the clipping merged
  // their Voronoi vertices and the vertex terms moved the merged vertex by
  // three of its four planes: the gradient was off by more than itself and the
  // line search failed. Each face's corner now moves by its own planes.
  const Domain box = load_domain("box");
  const Field field = make_field("radial", box);
  const Result r = mesh(box, field, hierarchical_at_defaults(600, 100, 4, 4));
  CHECK(r.report.valid);
  CHECK(r.report.status == Termination::Converged);
  for (const auto& [status, n] : r.report.leaf_status) CHECK(status == "converged");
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

TEST_CASE("both methods report progress, and stop when the callback says so", "[integration]") {
  const Domain box = load_domain("box");
  Field field = make_field("radial", box);
  // By cubature: sampled by the tetrahedron, one leaf of this tree ends
  // line_search_failed next to the frame's singular line (README, known
  // limits), and the run's status is not what this test is about.
  field.set_sampling(FieldSampling::Cubature);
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
                            NeighbourList neighbours, Vec3* cross) const override {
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

TEST_CASE("nodes out of the VOI's reach are left out, and none of their seeds gets a cell in the VOI", "[integration]") {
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

TEST_CASE("a hierarchical run counts the nodes out of the VOI's reach apart in its report", "[integration]") {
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
