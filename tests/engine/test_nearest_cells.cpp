// Cells built from their nearest seeds against the cells of the Delaunay
// triangulation of all seeds, on the same seeds: the same energy to 1e-12
// relative and the same gradient to 1e-10 of its largest component.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "cvtmesh/engine/builtin_domains.hpp"
#include "cvtmesh/engine/energy.hpp"
#include "cvtmesh/engine/evaluation.hpp"
#include "cvtmesh/engine/field.hpp"
#include "cvtmesh/engine/levy_liu.hpp"
#include "cvtmesh/engine/parallel.hpp"
#include "cvtmesh/engine/rvd.hpp"
#include "cvtmesh/engine/sampling.hpp"
#include "cvtmesh/io/domain_io.hpp"

using namespace cvtmesh;

namespace {

void check_same_evaluation(const Region& region, const CellEnergy& energy, const std::vector<Vec3>& seeds,
                           double energy_tol = 1e-12, double gradient_tol = 1e-10) {
  const Evaluation nearest = evaluate(region, energy, seeds, CellSource::NearestSeeds);
  const Evaluation exact = evaluate(region, energy, seeds, CellSource::Triangulation);
  INFO("cells cut as ConvexCells: " << nearest.fallback_cells << " of " << seeds.size());
  CHECK(nearest.energy == Approx(exact.energy).epsilon(energy_tol));
  double largest = 0, off = 0, volume = 0;
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    largest = std::max(largest, exact.gradient[i].cwiseAbs().maxCoeff());
    off = std::max(off, (nearest.gradient[i] - exact.gradient[i]).cwiseAbs().maxCoeff());
    volume += nearest.cell[i].volume;
    INFO("cell " << i);
    REQUIRE(nearest.cell[i].volume == Approx(exact.cell[i].volume).epsilon(std::max(1e-10, energy_tol)).margin(1e-14));
  }
  // Where every seed is at its optimum (a lattice) the gradient is rounding:
  // measured then against one cell's E_i / h, (E / N) N^(1/3) / diagonal.
  const double n = static_cast<double>(seeds.size());
  const double scale = std::max(largest, std::abs(exact.energy) / std::cbrt(n * n) / region.diagonal());
  INFO("largest gradient component " << largest);
  CHECK(off <= gradient_tol * scale);
  CHECK(volume == Approx(region.volume()).epsilon(1e-9));
}

std::vector<Vec3> lattice(int n, const Box& box) {
  std::vector<Vec3> seeds;
  const Vec3 step = (box.hi - box.lo) / n;
  for (int x = 0; x < n; ++x)
    for (int y = 0; y < n; ++y)
      for (int z = 0; z < n; ++z)
        seeds.push_back(box.lo + Vec3(x + 0.5, y + 0.5, z + 0.5).cwiseProduct(step));
  return seeds;
}

}  // namespace

TEST_CASE("cells from the nearest seeds: a box region, every built-in field") {
  Box box;
  box.hi = Vec3(2, 1, 0.5);
  const Domain cube = make_box(box, 500);
  for (const char* name : {"iso", "constant", "radial", "well", "levy", "cylinder", "periodic", "periodic-radial"}) {
    INFO("field " << name);
    const Field field = make_field(name, cube);
    const std::vector<Vec3> seeds = sample_seeds(box, field, 800, 21);
    check_same_evaluation(Region::of_box(box), LpEnergy(field, 4), seeds);
  }
}

TEST_CASE("cells from the nearest seeds: the built-in VOIs") {
  for (const char* name : {"box", "cube20", "torus", "sphere-hole", "strata:3"}) {
    INFO("domain " << name);
    const Domain domain = load_domain(name);
    for (const char* f : {"iso", "radial"}) {
      INFO("field " << f);
      const Field field = make_field(f, domain);
      const std::vector<Vec3> seeds = sample_seeds(domain, field, 600, 22);
      check_same_evaluation(Region::voi(domain), LpEnergy(field, 4), seeds);
      check_same_evaluation(Region::voi(domain), LpEnergy(field, 2, 1, Derivatives::Total), seeds);
    }
  }
}

TEST_CASE("cells from the nearest seeds: pieces cut by every VOI tetrahedron (Levy and Liu)") {
  const Domain torus = load_domain("torus");
  const Field field = make_field("radial", torus);
  const LevyLiuModel model(field, torus);
  const std::vector<Vec3> seeds = sample_seeds(torus, field, 400, 23);
  check_same_evaluation(Region::voi(torus), *model.at(4, Derivatives::Gradient), seeds);
}

TEST_CASE("cells from the nearest seeds: degenerate seeds") {
  const Domain unit = make_box(Box{}, 200);
  const Field iso = make_field("iso", unit);
  const LpEnergy energy(iso, 4);
  SECTION("a lattice (every eight seeds cospherical)") {
    check_same_evaluation(Region::of_box(Box{}), energy, lattice(6, Box{}));
  }
  SECTION("a lattice with one seed moved") {
    std::vector<Vec3> seeds = lattice(6, Box{});
    seeds[100] += Vec3(0.01, 0.02, -0.015);
    check_same_evaluation(Region::of_box(Box{}), energy, seeds);
  }
  SECTION("duplicate seeds: the first of them owns the cell") {
    std::vector<Vec3> seeds = sample_seeds(Box{}, iso, 200, 24);
    seeds.push_back(seeds[17]);
    seeds.push_back(seeds[3]);
    const Evaluation ev = evaluate(Region::of_box(Box{}), energy, seeds);
    CHECK(ev.cell[200].volume == 0);
    CHECK(ev.cell[201].volume == 0);
    CHECK(ev.cell[17].volume > 0);
    check_same_evaluation(Region::of_box(Box{}), energy, seeds);
  }
  SECTION("a thin plate") {
    Box plate;
    plate.hi = Vec3(1, 1, 0.001);
    check_same_evaluation(Region::of_box(plate), energy, sample_seeds(plate, iso, 400, 25));
  }
  SECTION("far from the origin") {
    Box far;
    far.lo = Vec3::Constant(1e6);
    far.hi = Vec3::Constant(1e6 + 1);
    // Both paths cut planes of offsets 1e6 cells' widths (the exact path
    // reads most cells off relative circumcentres): digits cancel.
    check_same_evaluation(Region::of_box(far), energy, sample_seeds(far, iso, 400, 26), 1e-7, 1e-4);
  }
  SECTION("seeds crowded in a corner, the box mostly empty") {
    std::vector<Vec3> seeds = sample_seeds(Box{}, iso, 300, 27);
    for (Vec3& s : seeds) s *= 0.05;
    check_same_evaluation(Region::of_box(Box{}), energy, seeds);
  }
  SECTION("one seed, two seeds") {
    check_same_evaluation(Region::of_box(Box{}), energy, {Vec3(0.3, 0.4, 0.5)});
    check_same_evaluation(Region::of_box(Box{}), energy, {Vec3(0.3, 0.4, 0.5), Vec3(0.7, 0.4, 0.5)});
  }
}

TEST_CASE("cells from the nearest seeds: the same evaluation on one thread and on two") {
  const Domain torus = load_domain("torus");
  const Field field = make_field("levy", torus);
  const std::vector<Vec3> seeds = sample_seeds(torus, field, 3000, 28);
  const LpEnergy energy(field, 4);
  Evaluation one, two;
  {
    const ThreadLimit limit(1);
    one = evaluate(Region::voi(torus), energy, seeds);
  }
  {
    const ThreadLimit limit(2);
    const ThreadCensus census;
    two = evaluate(Region::voi(torus), energy, seeds);
    REQUIRE(census.threads() >= 2);
  }
  CHECK(one.energy == two.energy);
  CHECK(one.topology == two.topology);
  for (std::size_t i = 0; i < seeds.size(); ++i) REQUIRE(one.gradient[i] == two.gradient[i]);
}
