// The OVT pipeline at its defaults on the box and the torus: converged,
// valid meshes of power cells that follow the Hessian of f.
#include <catch2/catch.hpp>
#include <algorithm>
#include <chrono>
#include <iomanip>

#include "cvtmesh/cvtmesh.hpp"
#include "cvtmesh/engine/builtin_domains.hpp"
#include "support/thread_runs.hpp"

using namespace cvtmesh;

namespace {

// Each interior cell's value of the per-cell array `name`.
std::vector<double> interior(const Result& r, const std::string& name) {
  std::vector<char> boundary(r.mesh.cell_count(), 0);
  for (int f = 0; f < r.mesh.face_count(); ++f)
    if (r.mesh.neighbour[f] < 0) boundary[r.mesh.owner[f]] = 1;
  std::vector<double> out;
  for (const CellArray& a : r.cell_data)
    if (a.name == name)
      for (int c = 0; c < r.mesh.cell_count(); ++c)
        if (!boundary[c]) out.push_back(a.value[c]);
  return out;
}

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * (v.size() - 1))];
}

void check_converged_valid(const Result& r, const Domain& d, int seeds) {
  CHECK(r.report.status == Termination::Converged);
  CHECK(r.report.valid);
  CHECK(r.report.energy_model == "ovt");
  CHECK(r.report.cells == seeds + (r.report.refinement ? r.report.refinement->inserted : 0));
  CHECK(r.report.cells_volume == Approx(d.volume()).epsilon(1e-9));
  const auto& h = r.report.history;
  for (std::size_t k = 1; k < h.size(); ++k)
    if (h[k].stage == Stage::Descent && h[k - 1].stage == Stage::Descent) CHECK(h[k].energy <= h[k - 1].energy * (1 + 1e-12));
}

}  // namespace

TEST_CASE("OVT regression: g2 in the box with N kept, aspect:4 in the torus at the defaults, N = 500", "[integration]") {
  Options opt;
  opt.seeds = 500;
  opt.ovt.refine = false;  // g2's Hessian variation would refine to some 20,000 cells
  const Domain box = load_domain("box");
  const Result b = mesh(box, make_convex_function("g2", box), opt);
  check_converged_valid(b, box, 500);
  CHECK_FALSE(b.report.refinement);
  opt.ovt.refine = true;
  const Domain torus = load_domain("torus");
  const Result t = mesh(torus, make_convex_function("aspect:4", torus), opt);
  check_converged_valid(t, torus, 500);
  // Hess f = diag(32, 2, 2): cells four times longer across x than along it.
  const double median_ratio = quantile(interior(t, "shape_ratio"), 0.5);
  INFO("median interior shape ratio " << median_ratio);
  CHECK(median_ratio == Approx(4).epsilon(0.1));
}

TEST_CASE("OVT: the sampling conditions are measured per cell and histogrammed (section 3.3)", "[integration]") {
  const Domain box = make_box(Box{Vec3(-1, -1, -1), Vec3(1, 1, 1)}, 3000);
  Options opt;
  opt.seeds = 800;
  opt.ovt.refine = false;
  const Result r = mesh(box, make_convex_function("g2", box), opt);
  REQUIRE(r.report.ovt_quality);
  const OvtQuality& q = *r.report.ovt_quality;
  REQUIRE(q.histograms.size() == 3);
  for (const Histogram& h : q.histograms) {
    int total = 0;
    for (int c : h.counts) total += c;
    CHECK(total == r.report.cells);
    CHECK(h.min <= h.mean);
    CHECK(h.mean <= h.max);
  }
  for (const char* name : {"hessian_variation", "metric_shape_ratio", "modified_volume"})
    CHECK(std::any_of(r.cell_data.begin(), r.cell_data.end(), [&](const CellArray& a) {
      return a.name == name && static_cast<int>(a.value.size()) == r.report.cells;
    }));
  // Optimised cells are round in the Hessian metric and of equal modified volume (conditions 3 and 4).
  CHECK(q.shape_within > 0.8);
  CHECK(q.volume_spread < OvtQuality::beta1);
  CHECK(q.histograms[2].mean == Approx(1));
  // A quadratic f has one Hessian: no variation in any cell.
  const Result g1 = mesh(box, make_convex_function("g1", box), opt);
  CHECK(g1.report.ovt_quality->histograms[0].max == 0);
  CHECK(g1.report.ovt_quality->hessian_variation_within == 1);
  opt.quality_report = false;
  CHECK_FALSE(mesh(box, make_convex_function("g1", box), opt).report.ovt_quality);
}

TEST_CASE("OVT refinement (Algorithm 1, the default) ends when the converged mesh meets the sampling conditions", "[integration]") {
  // A quadratic f: no Hessian variation; the rounds split the interior cells
  // that are not round in the metric, the converged mesh has none left.
  for (const auto& [domain, function] : {std::pair<std::string, std::string>{"box", "g1"}, {"torus", "aspect:4"}}) {
    INFO(function << " in the " << domain);
    const Domain voi = load_domain(domain);
    Options opt;
    opt.seeds = 600;
    const Result r = mesh(voi, make_convex_function(function, voi), opt);
    REQUIRE(r.report.refinement);
    const RefinementSummary& s = *r.report.refinement;
    CHECK(s.end == "conditions_hold");
    CHECK(s.conditions_hold);
    CHECK(s.rounds >= 1);
    CHECK(s.converged_solves >= 1);
    CHECK(s.inserted > 0);
    CHECK(s.over_gamma == 0);
    CHECK(s.over_beta0 == 0);
    check_converged_valid(r, voi, 600);
    // Judged independently on the written cell data: every interior cell
    // within beta_0, the modified volumes within beta_1 of each other.
    const std::vector<double> shape = interior(r, "metric_shape_ratio");
    CHECK(*std::max_element(shape.begin(), shape.end()) <= OvtQuality::beta0);
    CHECK(r.report.ovt_quality->volume_spread <= OvtQuality::beta1);
  }
}

TEST_CASE("OVT refinement: g2's Hessian variation spends a small budget; misuse rejected by name") {
  const Domain box = make_box(Box{Vec3(-1, -1, -1), Vec3(1, 1, 1)}, 3000);
  const ConvexFunction g2 = make_convex_function("g2", box);
  Options opt;
  opt.seeds = 200;
  opt.ovt.refine = false;
  const Result start = mesh(box, g2, opt);
  opt.ovt.refine = true;
  opt.ovt.max_seeds = 1500;
  const Result r = mesh(box, g2, opt);
  REQUIRE(r.report.refinement);
  CHECK(r.report.refinement->end == "budget");
  CHECK(r.report.refinement->inserted == 1300);
  CHECK_FALSE(r.report.refinement->conditions_hold);
  CHECK(r.report.refinement->over_gamma > 0);
  check_converged_valid(r, box, 200);
  CHECK(r.report.cells == 1500);
  // Smaller cells vary less (0.33 to 0.17 of the domain's variation here).
  CHECK(r.report.ovt_quality->histograms[0].mean < 0.6 * start.report.ovt_quality->histograms[0].mean);
  CHECK(r.report.ovt_quality->volume_spread < OvtQuality::beta1);
  // A time limit holds through the rounds: the run ends with the seeds reached.
  opt.ovt.max_seeds = 0;
  opt.time_limit = 1;
  const auto begin = std::chrono::steady_clock::now();
  const Result timed = mesh(box, g2, opt);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  INFO("wall time " << wall << " s");
  CHECK(timed.report.status == Termination::TimeLimit);
  REQUIRE(timed.report.refinement);
  CHECK(timed.report.refinement->end == "not_converged");
  CHECK(timed.report.valid);
  CHECK(wall < 15);
  opt.time_limit = 0;
  opt.ovt.max_seeds = 100;
  CHECK_THROWS_WITH(mesh(box, g2, opt), Catch::Contains("is below the number to start from"));
  opt.ovt.max_seeds = 1000;
  opt.method = Method::Hierarchical;
  CHECK_THROWS_WITH(mesh(box, g2, opt), Catch::Contains("refinement (Algorithm 1) runs with the exact method"));
}

TEST_CASE("OVT by the hierarchical method: every leaf and merge converged, the energy of the exact method", "[integration]") {
  const Domain torus = load_domain("torus");
  const ConvexFunction f = make_convex_function("aspect:4", torus);
  Options opt;
  opt.seeds = 1200;
  opt.hierarchical.leaf_seeds = 300;
  opt.ovt.refine = false;  // the same N for both
  const Result exact = mesh(torus, f, opt);
  opt.method = Method::Hierarchical;
  opt.ovt.refine = true;  // the default: the hierarchical method keeps N
  const Result h = mesh(torus, f, opt);
  CHECK_FALSE(h.report.refinement);
  check_converged_valid(h, torus, 1200);
  CHECK(h.report.leaves >= 4);
  CHECK(h.report.merges == h.report.leaves - 1);
  CHECK(h.report.energy == Approx(exact.report.energy).epsilon(0.02));
  CHECK(h.report.shape_ratio.mean == Approx(exact.report.shape_ratio.mean).epsilon(0.05));
  // N seeds in the bounding box, held near the VOI by the falloff: those left
  // outside are dropped, as for the Lp-CVT energy (about 30% of them here).
  opt.hierarchical.preprocess = Preprocess::Density;
  const Result d = mesh(torus, f, opt);
  CHECK(d.report.status == Termination::Converged);
  CHECK(d.report.valid);
  CHECK(d.report.cells > 600);
  CHECK(d.report.cells_volume == Approx(torus.volume()).epsilon(1e-9));
}

TEST_CASE("OVT: the same mesh for 1 and 2 threads", "[integration]") {
  const Domain cube = make_cube_grid(4);
  Options opt;
  opt.seeds = 300;
  opt.ovt.max_seeds = 450;  // Algorithm 1's rounds and splits too
  const ConvexFunction f = make_convex_function("g2", cube);
  const auto [one, two] = test::run_on_one_and_two_threads(cube, f, opt);
  REQUIRE(one.report.refinement);
  CHECK(one.report.refinement->inserted > 0);
  REQUIRE(one.seeds.size() == two.seeds.size());
  for (std::size_t i = 0; i < one.seeds.size(); ++i) CHECK(one.seeds[i] == two.seeds[i]);
  CHECK(one.mesh.face_points == two.mesh.face_points);
  CHECK(one.report.energy == two.report.energy);
}

TEST_CASE("OVT: a constant sizing field evens out the cell volumes that the Hessian would vary (eq. 25)", "[integration]") {
  // g2's det Hess f grows from 8 at the centre to 14^3 in the corners of
  // [-1,1]^3: |V| ~ (det H)^(-1/5) varies by 3.5 between them (1.7 between
  // the 10th and the 90th percentiles of the interior cells).
  const Domain box = make_box(Box{Vec3(-1, -1, -1), Vec3(1, 1, 1)}, 3000);
  const ConvexFunction f = make_convex_function("g2", box);
  Options opt;
  opt.seeds = 1500;
  opt.ovt.refine = false;
  auto spread = [&](const Result& r) {
    const std::vector<double> v = interior(r, "volume");
    return quantile(v, 0.9) / quantile(v, 0.1);
  };
  const Result free = mesh(box, f, opt);
  opt.ovt.sizing = [](const Vec3&) { return 0.15; };
  const Result sized = mesh(box, f, opt);
  INFO("volume spread (90th / 10th percentile): " << spread(free) << " free, " << spread(sized) << " with the sizing");
  CHECK(spread(free) > 1.5);
  CHECK(spread(sized) < 1.4);
  CHECK(sized.report.valid);
}

TEST_CASE("OVT: misuse of the API is rejected by name") {
  const Domain box = load_domain("box");
  const ConvexFunction f = make_convex_function("g1", box);
  Options opt;
  opt.seeds = 50;
  opt.method = Method::LevyLiu;
  CHECK_THROWS_WITH(mesh(box, f, opt), Catch::Contains("the ovt energy runs with the exact and hierarchical methods"));
  opt.method = Method::Exact;
  opt.solver.p = 4;
  CHECK_THROWS_WITH(mesh(box, f, opt), Catch::Contains("the ovt energy has no power p"));
  opt.solver.p = 2;
  opt.ovt.density = [](const Vec3&) { return 1.0; };
  opt.ovt.sizing = [](const Vec3&) { return 0.1; };
  CHECK_THROWS_WITH(mesh(box, f, opt), Catch::Contains("exclude each other"));
  const ConvexFunction concave("concave", [](const Vec3& y) { return -y.squaredNorm(); });
  opt.ovt = {};
  CHECK_THROWS_WITH(mesh(box, concave, opt), Catch::Contains("'concave': the Hessian is not positive semi-definite"));
}
