#include <catch2/catch.hpp>
#include <iomanip>
#include <random>

#include "cvtmesh/engine/builtin_domains.hpp"
#include "cvtmesh/engine/subdomain.hpp"
#include "cvtmesh/io/domain_io.hpp"
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "cvtmesh/engine/energy.hpp"
#include "cvtmesh/engine/evaluation.hpp"
#include "cvtmesh/engine/levy_liu.hpp"
#include "cvtmesh/engine/parallel.hpp"
#include "cvtmesh/engine/rvd.hpp"
#include "cvtmesh/engine/sampling.hpp"
#include "cvtmesh/engine/solver.hpp"
#include "cvtmesh/engine/vertex_faces.hpp"
#include "support/gradient_check.hpp"
#include "support/linear_field.hpp"

using namespace cvtmesh;
using cvtmesh::test::check_gradient_of;
using cvtmesh::test::linear_field;

namespace {

// int over the tet (a, b, c, d) of |y - x|^2: V/20 (sum |v_k - x|^2 + |sum (v_k - x)|^2).
double tet_second_moment(const Vec3& x, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Vec3 v[4] = {a - x, b - x, c - x, d - x};
  double s = 0;
  for (const Vec3& w : v) s += w.squaredNorm();
  return tet_volume(a, b, c, d) / 20.0 * (s + (v[0] + v[1] + v[2] + v[3]).squaredNorm());
}

struct NamedDomain {
  const char* name;
  Domain domain;
};

std::vector<NamedDomain> gradient_domains() {
  std::vector<NamedDomain> d;
  d.push_back({"box", make_box(Box{Vec3(-1, -1, -1), Vec3(1, 1, 1)}, 200)});
  d.push_back({"cube20", make_cube_grid(20)});
  d.push_back({"torus", make_torus(1.0, 0.4, 500)});
  d.push_back({"sphere-hole", make_sphere_hole()});
  // The middle stratum of Test 3's model, meshed on its own: curved faceted
  // top and bottom, as region-by-region meshing optimises it.
  d.push_back({"stratum 2", subdomain(make_strata(3), 2).domain});
  return d;
}

// A fixed rotation, and a framed field's frame that is that rotation everywhere.
Mat3 rotation() { return Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix(); }
Field::FrameWithDerivatives constant_frame(const Mat3& R) {
  return [R](const Vec3&) {
    Field::FrameJet f;
    f.P = R;
    for (Mat3& d : f.dP) d.setZero();
    return f;
  };
}

// Two fields give the same energy (to 1e-12) and gradient (to 1e-10 of its
// largest) at p = 2, 4 and 6.
void check_same_energy(const Region& region, const Field& a_field, const Field& b_field, const std::vector<Vec3>& seeds) {
  for (int p : {2, 4, 6}) {
    const Evaluation a = evaluate(region, LpEnergy(a_field, p), seeds);
    const Evaluation b = evaluate(region, LpEnergy(b_field, p), seeds);
    INFO("p = " << p);
    CHECK(a.energy == Approx(b.energy).epsilon(1e-12));
    double worst = 0, largest = 0;
    for (std::size_t i = 0; i < seeds.size(); ++i) {
      worst = std::max(worst, (a.gradient[i] - b.gradient[i]).norm());
      largest = std::max(largest, b.gradient[i].norm());
    }
    CHECK(worst <= 1e-10 * largest);
  }
}

// The relative gap between the energy under `sampling` and the cubature's at
// 1,000 and 8,000 random seeds (p = 4).
std::vector<double> gap_to_cubature(const Domain& domain, Field field, FieldSampling sampling) {
  const Region region = Region::voi(domain);
  std::vector<double> gap;
  for (int n : {1000, 8000}) {
    const std::vector<Vec3> s = sample_seeds(domain, field, n, 11);
    field.set_sampling(sampling);
    const double sampled = evaluate(region, LpEnergy(field, 4), s).energy;
    field.set_sampling(FieldSampling::Cubature);
    const double by_cubature = evaluate(region, LpEnergy(field, 4), s).energy;
    gap.push_back(std::abs(sampled - by_cubature) / by_cubature);
  }
  return gap;
}

}  // namespace

TEST_CASE("f_aniso with M = I and p = 2 equals f_cent and its gradient 2V(x - c)") {
  const Domain cube = make_cube_grid(4);
  const Field iso = make_field("iso", cube);
  const std::vector<Vec3> seeds = sample_seeds(cube, iso, 60, 7);
  const Region region = Region::voi(cube);
  const LpEnergy e(iso, 2, 0);
  const Evaluation ev = evaluate(region, e, seeds);
  const RestrictedDiagram rvd(region, seeds);
  std::vector<ConvexCell> pieces;
  double cent = 0;
  for (int i = 0; i < rvd.size(); ++i) {
    rvd.cell(i, pieces);
    double vol = 0;
    Vec3 moment = Vec3::Zero();
    for (const auto& piece : pieces) {
      const Vec3 c = piece.vertex_mean();
      for (int f = 0; f < piece.face_count(); ++f) {
        const int* l = piece.face_begin(f);
        for (int k = 1; k + 1 < piece.face_size(f); ++k) {
          const Vec3 &a = piece.vertex(l[0]), &b = piece.vertex(l[k]), &d = piece.vertex(l[k + 1]);
          cent += tet_second_moment(seeds[i], c, a, b, d);
          const double v = tet_volume(c, a, b, d);
          vol += v;
          moment += v * (c + a + b + d) / 4;
        }
      }
    }
    const Vec3 grad = 2 * vol * (seeds[i] - moment / vol);
    CHECK((ev.gradient[i] - grad).norm() <= 1e-10 * std::max(1e-12, grad.norm()) + 1e-14);
  }
  CHECK(ev.energy == Approx(cent).epsilon(1e-12));
}

TEST_CASE("the gradient matches central differences in a box, for p = 2 to 8 and a varying field", "[integration]") {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.05, 0.95);
  std::vector<Vec3> seeds(40);
  for (auto& s : seeds) s = Vec3(u(rng), u(rng), u(rng));
  const Region region = Region::of_box(Box{});
  const Field field = linear_field();
  for (int p : {2, 4, 6, 8}) check_gradient_of(region, LpEnergy(field, p, p), seeds, 3, "linear, p = " + std::to_string(p));
}

TEST_CASE("the gradient matches central differences in the torus, for p = 2 to 6 and a varying field", "[integration]") {
  // A coarse torus keeps the many pieces of boundary cells affordable.
  const Domain torus = make_torus(1.0, 0.4, 500);
  const std::vector<Vec3> seeds = sample_seeds(torus, make_field("iso", torus), 60, 13);
  const Region region = Region::voi(torus);
  const Field field = linear_field();
  for (int p : {2, 4, 6}) check_gradient_of(region, LpEnergy(field, p, p), seeds, 30, "linear, p = " + std::to_string(p));
}

TEST_CASE("the preconditioner blocks of eq. (6) are symmetric positive definite") {
  const Domain cube = make_cube_grid(3);
  const Field field = make_field("radial", cube);
  const std::vector<Vec3> seeds = sample_seeds(cube, field, 50, 17);
  const Evaluation ev = evaluate(Region::voi(cube), LpEnergy(field, 4), seeds);
  for (const auto& c : ev.cell) {
    CHECK((c.hessian - c.hessian.transpose()).norm() <= 1e-12 * c.hessian.norm());
    CHECK(Eigen::SelfAdjointEigenSolver<Mat3>(c.hessian).eigenvalues().minCoeff() > 0);
  }
}

TEST_CASE("energy evaluation does not depend on the thread count") {
  const Domain cube = make_cube_grid(4);
  const Field field = make_field("levy", cube);
  const std::vector<Vec3> seeds = sample_seeds(cube, field, 200, 19);
  double e1;
  {
    ThreadLimit one(1);
    e1 = evaluate(Region::voi(cube), LpEnergy(field, 4), seeds).energy;
  }
  ThreadLimit two(2);
  const ThreadCensus census;
  for (int run = 0; run < 5; ++run) CHECK(evaluate(Region::voi(cube), LpEnergy(field, 4), seeds).energy == e1);
  INFO("threads that ran the 2-thread evaluations: " << census.threads() << " (the test needs two cores)");
  CHECK(census.threads() >= 2);
}


TEST_CASE("energy and gradient do not depend on the thread count where the triangulation is built in parallel") {
  // 25,000 seeds: above the size from which CGAL inserts them concurrently,
  // which leaves tetrahedra and their corners in an order that varies.
  const Box b;
  const Field field = make_field("constant", make_cube_grid(2));
  const std::vector<Vec3> seeds = sample_seeds(b, field, 25000, 29);
  Evaluation one;
  {
    ThreadLimit limit(1);
    one = evaluate(Region::of_box(b), LpEnergy(field, 4), seeds);
  }
  ThreadLimit limit(2);
  for (int run = 0; run < 2; ++run) {
    const Evaluation two = evaluate(Region::of_box(b), LpEnergy(field, 4), seeds);
    CHECK(two.energy == one.energy);
    CHECK(two.gradient == one.gradient);
  }
}

TEST_CASE("the gradient is that of the computed energy for every built-in field and domain, at random seeds", "[integration]") {
  for (const NamedDomain& d : gradient_domains()) {
    const Region region = Region::voi(d.domain);
    for (const char* spec : {"iso", "constant", "radial", "well", "levy", "cylinder", "periodic", "periodic-radial"}) {
      Field field = make_field(spec, d.domain);
      const std::vector<Vec3> seeds = sample_seeds(d.domain, field, 150, 23);
      INFO("domain " << d.name);
      for (FieldSampling s : {FieldSampling::Cubature, FieldSampling::Tetrahedron, FieldSampling::Frame}) {
        field.set_sampling(s);
        INFO("sampling " << to_string(s));
        for (int p : {2, 4}) check_gradient_of(region, LpEnergy(field, p), seeds, 37, std::string(spec) + ", p = " + std::to_string(p));
      }
    }
  }
}

TEST_CASE("a field sampled by the tetrahedron: exact where M does not vary, near the cubature where it does") {
  const Domain box = make_box(Box{Vec3(0, 0, 0), Vec3(1, 1, 1)}, 200);
  const Region region = Region::voi(box);
  // A frame that does not vary, given as a varying field: the closed form
  // over the fan's tetrahedra must be the uniform field's energy and gradient.
  const Mat3 R = rotation();
  Field rotated = Field::framed("rotated", constant_frame(R), Vec3(1, 2, 2));
  REQUIRE(rotated.varies());
  REQUIRE(rotated.resolved_sampling() == FieldSampling::Tetrahedron);
  const Field uniform = Field::uniform("rotated", Mat3(Vec3(0.5, 1, 1).asDiagonal()) * R);
  const std::vector<Vec3> seeds = sample_seeds(box, uniform, 300, 5);
  check_same_energy(region, rotated, uniform, seeds);
  // The radial frame varies: sampling it once per tetrahedron differs from the
  // cubature by an error of the order of the frame's variation across a
  // tetrahedron squared, so the gap closes as the cells shrink.
  const std::vector<double> gap = gap_to_cubature(box, make_field("radial", box), FieldSampling::Tetrahedron);
  INFO("relative gap at 1,000 and 8,000 seeds: " << gap[0] << ", " << gap[1]);
  CHECK(gap[1] < 0.5 * gap[0]);
  CHECK(gap[1] < 3e-4);
}

TEST_CASE("a frame sampled by the tetrahedron: exact where it does not vary, near the cubature where it does") {
  const Domain box = make_box(Box{Vec3(-1, -1, -1), Vec3(1, 1, 1)}, 200);
  const Region region = Region::voi(box);
  // A constant frame with levy's density, given as a framed field: the frame
  // sampled once per tetrahedron is the frame everywhere, so the energy is
  // the cubature's (rho |A (y - x)|^p against |rho^(1/p) A (y - x)|^p: rounding).
  const Field levy = make_field("levy", box);
  Field rotated = Field::framed(
      "rotated", [&levy](const Vec3& y) { return levy.density(y); },
      [&levy](const Vec3& y) { return levy.density_jet(y); }, constant_frame(rotation()), Vec3(1, 2, 2));
  REQUIRE(rotated.resolved_sampling() == FieldSampling::Frame);
  Field by_cubature = rotated;
  by_cubature.set_sampling(FieldSampling::Cubature);
  const std::vector<Vec3> seeds = sample_seeds(box, levy, 300, 5);
  check_same_energy(region, rotated, by_cubature, seeds);
  // levy's radial frame varies: the gap to the cubature is that of the
  // frame's variation across a tetrahedron, and closes as the cells shrink.
  REQUIRE(make_field("levy", box).resolved_sampling() == FieldSampling::Frame);
  const std::vector<double> gap = gap_to_cubature(box, make_field("levy", box), FieldSampling::Frame);
  INFO("relative gap at 1,000 and 8,000 seeds: " << gap[0] << ", " << gap[1]);
  CHECK(gap[1] < 0.5 * gap[0]);
  CHECK(gap[1] < 1e-3);
}

TEST_CASE("the gradient is that of the computed energy with eq. (10)'s induced p-norm", "[integration]") {
  // The induced norm costs an iterative solve per sample (seven for the
  // cylinder field's differenced jet), so the cases are fewer than above.
  struct Case {
    const char* domain;
    const char* field;
    int p, seeds;
  };
  const Domain box = make_box(Box{Vec3(-1, -1, -1), Vec3(1, 1, 1)}, 200), torus = make_torus(1.0, 0.4, 500);
  for (const Case& c : {Case{"box", "radial", 4, 60}, Case{"box", "periodic-radial", 6, 60}, Case{"box", "cylinder", 4, 40},
                        Case{"torus", "radial", 4, 40}}) {
    const Domain& d = std::string(c.domain) == "box" ? box : torus;
    Field field = make_field(c.field, d);
    field.set_normalisation(Normalisation::InducedNorm);
    const std::vector<Vec3> seeds = sample_seeds(d, field, c.seeds, 23);
    INFO("domain " << c.domain);
    check_gradient_of(Region::voi(d), LpEnergy(field, c.p), seeds, c.seeds / 5,
                      std::string(c.field) + " (pnorm), p = " + std::to_string(c.p));
  }
}

TEST_CASE("the gradient is that of the computed energy at optimised seeds", "[integration]") {
  for (const NamedDomain& d : gradient_domains()) {
    const Region region = Region::voi(d.domain);
    for (const char* spec : {"radial", "cylinder", "periodic"}) {
      const Field field = make_field(spec, d.domain);
      SolverOptions opt;
      opt.p = 4;
      opt.lloyd_iterations = 5;
      opt.max_iterations = 10;
      const std::vector<Vec3> seeds = optimise(sample_seeds(d.domain, field, 120, 29), region, field, opt).seeds;
      INFO("domain " << d.name);
      check_gradient_of(region, LpEnergy(field, 4), seeds, 29, std::string(spec) + ", p = 4");
      Field other = field;  // and the other sampling than the field's default
      other.set_sampling(field.resolved_sampling() == FieldSampling::Cubature ? FieldSampling::Tetrahedron
                                                                              : FieldSampling::Cubature);
      check_gradient_of(region, LpEnergy(other, 4), seeds, 29, std::string(spec) + " (" + to_string(other.sampling()) + "), p = 4");
    }
  }
}

TEST_CASE("the gradient holds at a vertex where four faces of a cell meet (five seeds on a sphere)") {
  // Five seeds on a sphere about c with no other seed inside it share the
  // Voronoi vertex c: the circumcentres of their Delaunay tetrahedra coincide,
  // the clipping merges them, and in three of the cells four faces meet at c.
  // Perturbed, that vertex splits; each face moves its corner along its
  // lines with its neighbours in its loop (cell_motion.hpp). An energy
  // integrated exactly is differentiable there (the cells move continuously),
  // so its central differences must agree; the cubature's is not quite (its
  // error differs on the two sides of the split), so it is left out here.
  const Box box{Vec3(0, 0, 0), Vec3(1, 1, 1)};
  const Domain cube = make_box(box, 200);
  const Vec3 c(0.47, 0.52, 0.49);
  const double r = 0.15;
  std::vector<Vec3> seeds;
  for (Vec3 u : {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(-0.6, -0.8, 0), Vec3(0, -0.6, -0.8)})
    seeds.push_back(c + r * u.normalized());
  for (const Vec3& y : sample_seeds(box, make_field("iso", cube), 80, 11))
    if ((y - c).norm() > 1.3 * r) seeds.push_back(y);
  const Region region = Region::of_box(box);
  {  // the configuration is the degenerate one
    const RestrictedDiagram rvd(region, seeds);
    std::vector<ConvexCell> pieces;
    int degenerate = 0;
    for (int i = 0; i < 5; ++i) {
      rvd.cell(i, pieces);
      REQUIRE(pieces.size() == 1);
      VertexFaces faces;
      faces.build(pieces[0]);
      for (int v = 0; v < pieces[0].vertex_count(); ++v)
        if (faces.count(v) > 3 && (pieces[0].vertex(v) - c).norm() < 1e-12) ++degenerate;
    }
    REQUIRE(degenerate >= 1);
  }
  for (const char* spec : {"constant", "iso"}) {
    const Field field = make_field(spec, cube);
    for (int p : {2, 4}) check_gradient_of(region, LpEnergy(field, p), seeds, 1, std::string(spec) + ", p = " + std::to_string(p));
  }
  const Field radial = make_field("radial", cube);  // Levy and Liu's pieces are uniform too
  const LevyLiuModel levy_liu(radial, cube);
  check_gradient_of(Region::voi(cube), *levy_liu.at(4, Derivatives::Gradient), seeds, 1, "levy-liu, p = 4");
}

TEST_CASE("the cubature energy does not depend on the order of the clips") {
  const Field field = make_field("periodic", make_cube_grid(2));
  const std::vector<Vec3> seeds = {Vec3(0.5, 0.5, 0.5), Vec3(0.9, 0.6, 0.4), Vec3(0.3, 0.1, 0.6),
                                   Vec3(0.4, 0.7, 0.05), Vec3(0.55, 0.35, 0.95)};
  const LpEnergy e(field, 4);
  const Neighbours nb = delaunay_neighbours(seeds);
  std::vector<int> order = {1, 2, 3, 4};
  double first = 0;
  do {
    ConvexCell cell = ConvexCell::box(Box{});
    for (int k : order) cell.clip(bisector(seeds[0], seeds[k]), PlaneTag::bisector(k));
    std::vector<Vec3> cross(nb.count(0));
    const double energy = e.integrate(0, seeds, {cell}, nb.of(0), cross.data()).energy;
    if (first == 0) first = energy;
    CHECK(energy == Approx(first).epsilon(1e-13));
  } while (std::next_permutation(order.begin(), order.end()));
}

TEST_CASE("for a uniform M the closed-form moments equal the cubature, for p = 2 to 8") {
  const Domain torus = make_torus(1.0, 0.4, 500);
  const Region region = Region::voi(torus);
  Mat3 M;
  M << 0.9, 0.2, -0.1, 0.0, 0.6, 0.3, 0.1, 0.0, 1.0;
  const Field uniform = Field::uniform("uniform", M);
  // The same matrix behind a callable: sampled at every cubature point.
  const Field sampled("sampled", [](const Vec3&) { return 1.0; }, [M](const Vec3&, int) { return M; });
  const std::vector<Vec3> seeds = sample_seeds(torus, uniform, 80, 43);
  for (int p : {2, 4, 6, 8}) {
    const Evaluation a = evaluate(region, LpEnergy(uniform, p, 1, Derivatives::Gradient, Moments::Second), seeds);
    const Evaluation b = evaluate(region, LpEnergy(sampled, p, 1, Derivatives::Gradient, Moments::Second), seeds);
    INFO("p = " << p);
    CHECK(a.energy == Approx(b.energy).epsilon(1e-12));
    double scale = 0;
    for (const Vec3& g : b.gradient) scale = std::max(scale, g.norm());
    for (std::size_t i = 0; i < seeds.size(); ++i) {
      CHECK((a.gradient[i] - b.gradient[i]).norm() <= 1e-10 * scale);
      CHECK((a.cell[i].hessian - b.cell[i].hessian).norm() <= 1e-10 * b.cell[i].hessian.norm());
      CHECK((a.cell[i].covariance - b.cell[i].covariance).norm() <= 1e-10 * b.cell[i].covariance.norm() + 1e-300);
      CHECK(a.cell[i].volume == Approx(b.cell[i].volume).epsilon(1e-12));
    }
  }
}

TEST_CASE("an isotropic field integrated as rho sum (y - x)^p equals the same field given as the matrix rho^(1/p) I", "[integration]") {
  // The periodic field of BD (isotropic: its own path, with its density's
  // value and gradient from one call) against its density behind a matrix
  // callable (M and dM/dy sampled and differenced like any user's field).
  const Domain torus = make_torus(1.0, 0.4, 500);
  const Region region = Region::voi(torus);
  const Field periodic = make_field("periodic", torus);
  REQUIRE(periodic.isotropic());
  Field matrix("matrix", [&periodic](const Vec3& y) { return periodic.density(y); },
               [&periodic](const Vec3& y, int p) -> Mat3 { return std::pow(periodic.density(y), 1.0 / p) * Mat3::Identity(); });
  matrix.set_length_scale(periodic.length_scale());
  REQUIRE_FALSE(matrix.isotropic());
  const std::vector<Vec3> seeds = sample_seeds(torus, periodic, 120, 43);
  for (int p : {2, 4, 6}) {
    INFO("p = " << p);
    const Evaluation a = evaluate(region, LpEnergy(periodic, p, 1, Derivatives::Gradient, Moments::Second), seeds);
    const Evaluation b = evaluate(region, LpEnergy(matrix, p, 1, Derivatives::Gradient, Moments::Second), seeds);
    const Evaluation e = evaluate(region, LpEnergy(periodic, p, 1, Derivatives::None), seeds);
    CHECK(a.energy == Approx(b.energy).epsilon(1e-12));
    CHECK(e.energy == Approx(a.energy).epsilon(1e-14));  // with and without derivatives: the same integrand
    double scale = 0;
    for (const Vec3& g : b.gradient) scale = std::max(scale, g.norm());
    for (std::size_t i = 0; i < seeds.size(); ++i) {
      // b's dM/dy is differenced (step 1e-7 of the length): agreement to about 1e-8.
      CHECK((a.gradient[i] - b.gradient[i]).norm() <= 1e-6 * scale);
      CHECK((a.cell[i].hessian - b.cell[i].hessian).norm() <= 1e-10 * b.cell[i].hessian.norm());
      CHECK(a.cell[i].mass == Approx(b.cell[i].mass).epsilon(1e-12));
      CHECK((a.cell[i].covariance - b.cell[i].covariance).norm() <= 1e-10 * b.cell[i].covariance.norm() + 1e-300);
    }
  }
}

TEST_CASE("the total gradient of an isotropic field at p = 2 is eq. (3)'s, equal to the sum of the exact derivatives") {
  const Domain torus = make_torus(1, 0.4, 1500);
  const Region region = Region::voi(torus);
  const Mat3 rotation = Eigen::AngleAxisd(0.4, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  for (const Field& field :
       {make_field("iso", torus), Field::uniform("scaled rotation", 1.7 * rotation), make_field("constant", torus)}) {
    INFO(field.name());
    const std::vector<Vec3> seeds = sample_seeds(torus, field, 300, 71);
    for (int p : {2, 4}) {
      const Evaluation a = evaluate(region, LpEnergy(field, p, 1, Derivatives::Gradient), seeds);
      const Evaluation b = evaluate(region, LpEnergy(field, p, 1, Derivatives::Total), seeds);
      CHECK(b.energy == Approx(a.energy).epsilon(1e-12));
      double scale = 0;
      for (const Vec3& g : a.gradient) scale = std::max(scale, g.norm());
      for (std::size_t i = 0; i < seeds.size(); ++i) {
        CHECK((a.gradient[i] - b.gradient[i]).norm() <= 1e-10 * scale);
        CHECK((a.cell[i].hessian - b.cell[i].hessian).norm() <= 1e-10 * a.cell[i].hessian.norm());
        CHECK(a.cell[i].volume == Approx(b.cell[i].volume).epsilon(1e-12));
      }
    }
  }
}
