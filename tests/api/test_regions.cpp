// Test 3 of the paper: a VOI meshed region by region through the API.
#include <catch2/catch.hpp>
#include <map>

#include "cvtmesh/cvtmesh.hpp"
#include "cvtmesh/engine/builtin_domains.hpp"
#include "cvtmesh/engine/subdomain.hpp"
#include "support/thread_runs.hpp"

using namespace cvtmesh;

namespace {

Options strata_run(Method method) {
  Options opt;
  opt.method = method;
  opt.region_seeds = {{1, 150}, {2, 100}, {3, 120}};
  opt.solver.p = 4;
  opt.solver.lloyd_iterations = 10;
  opt.solver.max_iterations = 15;
  opt.hierarchical.leaf_seeds = 50;
  opt.hierarchical.depth = 2;
  return opt;
}

}  // namespace

TEST_CASE("Test 3: the strata meshed region by region, by each method, with the well field", "[integration]") {
  const Domain strata = make_strata(3);
  const Field well = make_field("well", strata);
  for (Method method : {Method::Exact, Method::Hierarchical, Method::LevyLiu}) {
    INFO(to_string(method));
    const Options opt = strata_run(method);
    const Result r = mesh(strata, well, opt);
    CHECK(r.report.valid);
    CHECK(r.report.cells_volume == Approx(strata.volume()).epsilon(1e-9));
    REQUIRE(r.report.regions.size() == 3);
    double energy = 0;
    for (const RegionSummary& g : r.report.regions) {
      CHECK(g.seeds == opt.region_seeds.at(g.region));
      CHECK(g.cells == g.seeds);
      energy += g.energy;
    }
    CHECK(energy == Approx(r.report.energy).epsilon(1e-12));
    // Each cell is in its seed's region and lies there whole: its region's
    // cells fill exactly that region's volume.
    std::map<int, double> volume;
    const auto v = std::find_if(r.cell_data.begin(), r.cell_data.end(), [](const CellArray& a) { return a.name == "volume"; });
    REQUIRE(v != r.cell_data.end());
    for (int c = 0; c < r.mesh.cell_count(); ++c) volume[r.mesh.cell_region[c]] += v->value[c];
    for (int region : {1, 2, 3})
      CHECK(volume[region] == Approx(subdomain(strata, region).domain.volume()).epsilon(1e-9));
    // No seed left its region.
    for (int c = 0; c < r.mesh.cell_count(); ++c) {
      const int t = strata.locate(r.seeds[r.mesh.cell_seed[c]]);
      if (t >= 0) CHECK(strata.tet_region()[t] == r.mesh.cell_region[c]);
    }
  }
}

TEST_CASE("region by region, the energy is the sum of the regions' own optima: above the whole VOI's", "[integration]") {
  const Domain strata = make_strata(3);
  const Field well = make_field("well", strata);
  Options opt = strata_run(Method::Exact);
  const Result regions = mesh(strata, well, opt);
  opt.region_seeds.clear();
  opt.seeds = 370;
  const Result whole = mesh(strata, well, opt);
  CHECK(whole.report.valid);
  CHECK(regions.report.energy > whole.report.energy);
  CHECK(regions.report.energy < 1.2 * whole.report.energy);
}

TEST_CASE("region by region: the same mesh for 1 and 2 threads") {
  const Domain strata = make_strata(3);
  Options opt = strata_run(Method::Exact);
  opt.solver.max_iterations = 5;
  const auto [one, two] = test::run_on_one_and_two_threads(strata, make_field("well", strata), opt);
  CHECK(one.seeds == two.seeds);
  CHECK(one.mesh.face_points == two.mesh.face_points);
  CHECK(one.report.energy == two.report.energy);
}

TEST_CASE("region by region: bad seed counts are rejected by name") {
  const Domain strata = make_strata(2);
  const Field iso = make_field("iso", strata);
  Options opt;
  opt.region_seeds = {{1, 10}, {2, 10}};
  CHECK_THROWS_WITH(mesh(strata, iso, opt), Catch::Contains("region 3 of the VOI has no seed count"));
  opt.region_seeds = {{1, 10}, {2, 10}, {3, 10}, {7, 10}};
  CHECK_THROWS_WITH(mesh(strata, iso, opt), Catch::Contains("the VOI has no region 7"));
  opt.region_seeds = {{1, 10}, {2, 0}, {3, 10}};
  CHECK_THROWS_WITH(mesh(strata, iso, opt), Catch::Contains("region 2 needs at least 1 seed"));
  opt.region_seeds = {{1, 10}, {2, 10}, {3, 10}};
  opt.initial_seeds = {Vec3(1, 1, 0.5)};
  CHECK_THROWS_WITH(mesh(strata, iso, opt), Catch::Contains("initial seeds cannot be combined"));
  opt.initial_seeds.clear();
  CHECK_THROWS_WITH(mesh(strata, make_convex_function("g1", strata), opt), Catch::Contains("not the ovt energy"));
}
