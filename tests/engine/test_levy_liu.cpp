// The Levy-Liu baseline: M constant per VOI tetrahedron, every cell cut by
// the tetrahedra it meets, exact sums over the pieces.
#include <catch2/catch.hpp>

#include "cvtmesh/engine/builtin_domains.hpp"
#include "cvtmesh/engine/energy.hpp"
#include "cvtmesh/engine/error.hpp"
#include "cvtmesh/engine/evaluation.hpp"
#include "cvtmesh/engine/levy_liu.hpp"
#include "cvtmesh/engine/rvd.hpp"
#include "cvtmesh/engine/sampling.hpp"
#include "cvtmesh/engine/solver.hpp"
#include "support/gradient_check.hpp"

using namespace cvtmesh;
using cvtmesh::test::check_gradient_of;

namespace {

struct NamedDomain {
  const char* name;
  Domain domain;
};

std::vector<NamedDomain> domains() {
  std::vector<NamedDomain> d;
  d.push_back({"box", make_box(Box{Vec3(-1, -1, -1), Vec3(1, 1, 1)}, 200)});
  d.push_back({"cube6", make_cube_grid(6)});
  d.push_back({"torus", make_torus(1.0, 0.4, 500)});
  d.push_back({"sphere-hole", make_sphere_hole()});
  return d;
}

}  // namespace

TEST_CASE("Levy-Liu: the gradient is exact (central differences to 1e-6) on the built-in fields and domains", "[integration]") {
  for (const NamedDomain& d : domains()) {
    const Region region = Region::voi(d.domain);
    for (const char* spec : {"radial", "levy", "cylinder", "periodic"}) {
      const Field field = make_field(spec, d.domain);
      const LevyLiuModel model(field, d.domain);
      const std::vector<Vec3> seeds = sample_seeds(d.domain, field, 120, 17);
      for (int p : {2, 4})
        check_gradient_of(region, *model.at(p, Derivatives::Gradient), seeds, 23,
                          std::string(d.name) + ", " + spec + ", p = " + std::to_string(p), 1e-6);
    }
  }
}

TEST_CASE("Levy-Liu: the gradient is exact at seeds it optimised") {
  const Domain torus = make_torus(1.0, 0.4, 500);
  const Region region = Region::voi(torus);
  const Field field = make_field("periodic", torus);
  const LevyLiuModel model(field, torus);
  SolverOptions opt;
  opt.p = 4;
  opt.lloyd_iterations = 5;
  opt.max_iterations = 15;
  const std::vector<Vec3> seeds = optimise(sample_seeds(torus, field, 120, 29), region, model, opt).seeds;
  // The default 1e-5: at these seeds some components are 1e-3 of the
  // largest, where the differences' rounding is a few 1e-6 of them.
  check_gradient_of(region, *model.at(4, Derivatives::Gradient), seeds, 11, "torus, periodic, optimised");
  // The total gradient the solver uses is the same.
  const Evaluation a = evaluate(region, *model.at(4, Derivatives::Gradient), seeds);
  const Evaluation b = evaluate(region, *model.at(4, Derivatives::Total), seeds);
  CHECK(a.energy == b.energy);
  for (std::size_t i = 0; i < seeds.size(); ++i) CHECK(a.gradient[i] == b.gradient[i]);
}

TEST_CASE("Levy-Liu: with a uniform field it is the continuous energy, and its pieces tile every cell") {
  const Domain torus = make_torus(1.0, 0.4, 500);
  const Region region = Region::voi(torus);
  const Field field = make_field("constant", torus);
  const std::vector<Vec3> seeds = sample_seeds(torus, field, 200, 5);
  for (int p : {2, 4}) {
    const Evaluation ll = evaluate(region, *LevyLiuModel(field, torus).at(p, Derivatives::Gradient), seeds);
    const Evaluation lp = evaluate(region, LpEnergy(field, p), seeds);
    INFO("p = " << p);
    CHECK(ll.energy == Approx(lp.energy).epsilon(1e-12));
    double scale = 0, volume = 0;
    for (const Vec3& g : lp.gradient) scale = std::max(scale, g.norm());
    for (std::size_t i = 0; i < seeds.size(); ++i) {
      CHECK((ll.gradient[i] - lp.gradient[i]).norm() <= 1e-10 * scale);
      CHECK(ll.cell[i].volume == Approx(lp.cell[i].volume).epsilon(1e-12));
      volume += ll.cell[i].volume;
    }
    CHECK(volume == Approx(torus.volume()).epsilon(1e-12));
  }
  // Each piece lies in the tetrahedron it names.
  const RestrictedDiagram rvd(region, seeds, Cutting::Tetrahedra);
  std::vector<ConvexCell> pieces;
  int interior_pieces = 0;
  for (int i = 0; i < rvd.size(); ++i) {
    rvd.cell(i, pieces);
    interior_pieces += pieces.size() > 1;
    for (const ConvexCell& piece : pieces) {
      REQUIRE(piece.source() >= 0);
      CHECK(torus.locate(piece.vertex_mean()) == piece.source());
    }
  }
  CHECK(interior_pieces == rvd.size());  // every cell of this coarse torus meets several tetrahedra
}

TEST_CASE("Levy-Liu: on a VOI fine for the field it ends within 1% of the exact method", "[integration]") {
  const Domain cube = make_cube_grid(12);
  const Region region = Region::voi(cube);
  const Field field = make_field("radial", cube);
  SolverOptions opt;
  opt.p = 4;
  const std::vector<Vec3> start = sample_seeds(cube, field, 150, 3);
  const LpModel exact(field);
  const LevyLiuModel ll(field, cube);
  const SolveResult a = optimise(start, region, exact, opt);
  const SolveResult b = optimise(start, region, ll, opt);
  CHECK(a.status == Termination::Converged);
  CHECK(b.status == Termination::Converged);
  const double ea = evaluate(region, *exact.at(4, Derivatives::Total), a.seeds).energy;
  const double eb = evaluate(region, *ll.at(4, Derivatives::Total), b.seeds).energy;
  INFO("exact " << ea << ", levy-liu " << eb);
  CHECK(std::abs(eb - ea) <= 0.01 * ea);
  // At the same seeds the two energies differ by the field's variation within a tetrahedron.
  const double eb_at_a = evaluate(region, *ll.at(4, Derivatives::Total), a.seeds).energy;
  CHECK(std::abs(eb_at_a - ea) <= 0.01 * ea);
}

TEST_CASE("Levy-Liu: box regions and other VOIs are refused") {
  const Domain cube = make_cube_grid(2);
  const Domain other = make_cube_grid(3);
  const Field field = make_field("radial", cube);
  const LevyLiuModel model(field, cube);
  const std::vector<Vec3> seeds = sample_seeds(cube, field, 20, 1);
  SolverOptions opt;
  opt.max_iterations = 2;
  CHECK_THROWS_AS(optimise(seeds, Region::of_box(Box{}), model, opt), InputError);
  CHECK_THROWS_AS(optimise(seeds, Region::voi(other), model, opt), InputError);
  CHECK_THROWS_AS(RestrictedDiagram(Region::of_box(Box{}), seeds, Cutting::Tetrahedra), InputError);
}
