// Degenerate input, as users feed it: seeds on a lattice (cospherical
// everywhere), duplicated, outside the VOI or on its boundary; one and two
// seeds; thin, far-away and tiny VOIs; a field with a 1e6 aspect ratio. Each
// gives a valid mesh (no NaN) or InputError, never a crash or a hang.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "cvtmesh/cvtmesh.hpp"
#include "cvtmesh/engine/builtin_domains.hpp"

using namespace cvtmesh;

namespace {

Options quick(int seeds, const std::string& method = "exact") {
  Options opt;
  opt.method = parse_method(method);
  opt.seeds = seeds;
  opt.solver.max_iterations = 20;
  opt.solver.lloyd_iterations = 10;
  opt.hierarchical.leaf_seeds = std::max(1, seeds / 4);
  opt.hierarchical.depth = 3;
  return opt;
}

Options from_seeds(std::vector<Vec3> seeds) {
  Options opt = quick(static_cast<int>(seeds.size()));
  opt.initial_seeds = std::move(seeds);
  return opt;
}

// A valid mesh that tiles the VOI, with finite energy and seeds.
void check_valid(const Result& r, const Domain& d, int cells) {
  CHECK(r.report.valid);
  CHECK(r.report.cells == cells);
  CHECK(r.report.cells_volume == Approx(d.volume()).epsilon(1e-9));
  CHECK(std::isfinite(r.report.energy));
  for (const Vec3& s : r.seeds) CHECK(s.allFinite());
}

// n^3 seeds at the centres (or, with `corners`, the nodes) of a grid in the unit cube.
std::vector<Vec3> lattice(int n, bool corners) {
  std::vector<Vec3> s;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k)
        s.push_back(corners ? Vec3(Vec3(i, j, k) / (n - 1)) : Vec3((Vec3(i, j, k) + Vec3::Constant(0.5)) / n));
  return s;
}

}  // namespace

TEST_CASE("seeds on a cubic lattice give a valid mesh: a vertex where eight cells meet has one name") {
  const Domain box = load_domain("box");
  const Field iso = make_field("iso", box);
  for (bool corners : {false, true}) {
    INFO((corners ? "grid nodes, some on the boundary" : "cell centres"));
    Options opt = from_seeds(lattice(corners ? 8 : 10, corners));
    // As given and after optimisation: the centred lattice is a CVT of the
    // cube already, the node lattice moves to the centred 8^3 lattice, with
    // residual offsets far below a cell but above rounding, where five or more
    // seeds are nearly equidistant from a point. That mesh has open cells; the
    // pipeline moves the seeds off the degeneracy (by 1e-7 of a cell) and
    // meshes those.
    for (int iterations : {0, 20}) {
      INFO(iterations << " iterations");
      opt.solver.max_iterations = iterations;
      opt.solver.lloyd_iterations = iterations;
      const Result r = mesh(box, iso, opt);
      check_valid(r, box, corners ? 512 : 1000);
      CHECK(r.report.problems.empty());
      if (iterations == 0 || !corners) {
        CHECK(r.report.seed_perturbation == 0);
        CHECK(r.mesh.points.size() < 2 * r.report.cells * 8u);
      } else {
        CHECK(r.report.seed_perturbation == 1e-7);
        CHECK(r.report.energy == Approx(512 * 3 * std::pow(0.125, 5) / 12).epsilon(1e-8));
      }
    }
  }
  // The centred 10^3 lattice is the CVT: its cells are the grid's cubes.
  const Result r = mesh(box, iso, from_seeds(lattice(10, false)));
  CHECK(r.report.energy == Approx(1000 * 3 * std::pow(0.1, 5) / 12).epsilon(1e-9));
}

TEST_CASE("duplicate seeds, and seeds outside the VOI or on its boundary, give a valid mesh") {
  const Domain box = load_domain("box");
  const Field iso = make_field("iso", box);
  const std::vector<Vec3> dup = {Vec3(0.3, 0.5, 0.5), Vec3(0.3, 0.5, 0.5), Vec3(0.7, 0.5, 0.5),
                                 Vec3(0.2, 0.2, 0.2), Vec3(0.8, 0.8, 0.8), Vec3(0.2, 0.2, 0.2)};
  const Result d = mesh(box, iso, from_seeds(dup));
  CHECK(d.report.valid);
  CHECK(d.report.cells_volume == Approx(1).epsilon(1e-9));
  const std::vector<Vec3> outside = {Vec3(0.5, 0.5, 0.5), Vec3(2, 2, 2),   Vec3(-1, 0.5, 0.5),
                                     Vec3(0, 0.5, 0.5),   Vec3(1, 1, 1),   Vec3(0.2, 0.8, 0.3)};
  const Result o = mesh(box, iso, from_seeds(outside));
  CHECK(o.report.valid);
  CHECK(o.report.cells_volume == Approx(1).epsilon(1e-9));
  const Domain torus = load_domain("torus");
  const Result t = mesh(torus, make_field("iso", torus), from_seeds({Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 0, 0),
                                                                     Vec3(0, 0, 3), Vec3(1.4, 0, 0)}));
  CHECK(t.report.valid);
  CHECK(t.report.cells_volume == Approx(torus.volume()).epsilon(1e-9));
}

TEST_CASE("one and two seeds give one and two cells, by both methods") {
  const Domain box = load_domain("box");
  const Field iso = make_field("iso", box);
  for (const char* method : {"exact", "hierarchical"})
    for (int n : {1, 2}) {
      INFO(method << ", " << n << " seeds");
      const Result r = mesh(box, iso, quick(n, method));
      check_valid(r, box, n);
      // One seed: the cube's centroid, E = 3/12; two: the two halves, E = 2 (3/12) / 8 + ... = 0.1875.
      CHECK(r.report.energy == Approx(n == 1 ? 0.25 : 0.1875).epsilon(1e-5));
    }
}

TEST_CASE("thin, far-away and tiny boxes are meshed like the unit cube, scaled") {
  const Domain unit = load_domain("box");
  const Result reference = mesh(unit, make_field("iso", unit), quick(300));
  check_valid(reference, unit, 300);
  struct Case {
    const char* spec;
    double scale;  // E scales as length^5 (p = 2)
  } cases[] = {{"box:1e6,1e6,1e6,1000001,1000001,1000001", 1}, {"box:0,0,0,1e-6,1e-6,1e-6", 1e-6},
               {"box:-1e6,-1e6,-1e6,1e6,1e6,1e6", 2e6}};
  for (const Case& c : cases) {
    INFO(c.spec);
    const Domain d = load_domain(c.spec);
    const Result r = mesh(d, make_field("iso", d), quick(300));
    check_valid(r, d, 300);
    CHECK(r.report.energy == Approx(reference.report.energy * std::pow(c.scale, 5)).epsilon(2e-3));
  }
  for (const char* method : {"exact", "hierarchical"}) {
    const Domain plate = load_domain("box:0,0,0,1,1,0.001");
    const Result r = mesh(plate, make_field("iso", plate), quick(400, method));
    check_valid(r, plate, 400);
  }
}

TEST_CASE("a field with a 1e6 aspect ratio gives a valid mesh") {
  const Domain box = load_domain("box");
  Mat3 M = Mat3::Identity();
  M(0, 0) = 1e6;
  const Field needle = Field::uniform("aspect 1e6", M);
  for (const char* method : {"exact", "hierarchical"}) {
    const Result r = mesh(box, needle, quick(300, method));
    check_valid(r, box, r.report.cells);
    CHECK(r.report.cells > 250);
  }
}
