#include <catch2/catch.hpp>
#include <random>

#include "cvtmesh/engine/builtin_domains.hpp"
#include "cvtmesh/engine/domain_io.hpp"
#include <Eigen/Eigenvalues>

#include "cvtmesh/engine/evaluation.hpp"
#include "cvtmesh/engine/parallel.hpp"
#include "cvtmesh/engine/rvd.hpp"
#include "cvtmesh/engine/sampling.hpp"
#include "support/linear_field.hpp"

using namespace cvtmesh;
using cvtmesh::test::linear_field;

namespace {


// int over the tet (a, b, c, d) of |y - x|^2: V/20 (sum |v_k - x|^2 + |sum (v_k - x)|^2).
double tet_second_moment(const Vec3& x, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Vec3 v[4] = {a - x, b - x, c - x, d - x};
  double s = 0;
  for (const Vec3& w : v) s += w.squaredNorm();
  return tet_volume(a, b, c, d) / 20.0 * (s + (v[0] + v[1] + v[2] + v[3]).squaredNorm());
}

double central_difference(const Region& region, const LpEnergy& e, std::vector<Vec3> seeds, int i, int j,
                          double h) {
  seeds[i][j] += h;
  const double fp = evaluate(region, e, seeds).energy;
  seeds[i][j] -= 2 * h;
  const double fm = evaluate(region, e, seeds).energy;
  return (fp - fm) / (2 * h);
}

void check_gradient(const Region& region, const std::vector<Vec3>& seeds, int p, int stride) {
  const Field field = linear_field();
  const LpEnergy e(field, p, p);
  const Evaluation ev = evaluate(region, e, seeds);
  double scale = 0;
  for (const Vec3& g : ev.gradient) scale = std::max(scale, g.cwiseAbs().maxCoeff());
  const double h = 1e-6 * region.diagonal();
  for (int i = 0; i < static_cast<int>(seeds.size()); i += stride)
    for (int j = 0; j < 3; ++j) {
      const double fd = central_difference(region, e, seeds, i, j, h);
      INFO("p = " << p << ", seed " << i << ", coordinate " << j);
      CHECK(std::abs(fd - ev.gradient[i][j]) <= 1e-5 * scale);
    }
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

TEST_CASE("the gradient of Proposition 1 matches central differences in a box") {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.05, 0.95);
  std::vector<Vec3> seeds(40);
  for (auto& s : seeds) s = Vec3(u(rng), u(rng), u(rng));
  const Region region = Region::of_box(Box{});
  for (int p : {2, 4, 6, 8}) check_gradient(region, seeds, p, 3);
}

TEST_CASE("the gradient of Proposition 1 matches central differences in the torus") {
  // A coarse torus keeps the many pieces of boundary cells affordable.
  const Domain torus = make_torus(1.0, 0.4, 500);
  const std::vector<Vec3> seeds = sample_seeds(torus, make_field("iso", torus), 60, 13);
  const Region region = Region::voi(torus);
  for (int p : {2, 4, 6, 8}) check_gradient(region, seeds, p, 20);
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
  double e1, e2;
  {
    ThreadLimit one(1);
    e1 = evaluate(Region::voi(cube), LpEnergy(field, 4), seeds).energy;
  }
  {
    ThreadLimit two(2);
    e2 = evaluate(Region::voi(cube), LpEnergy(field, 4), seeds).energy;
  }
  CHECK(e1 == e2);
}

TEST_CASE("a cell's energy alone equals the full integration's, to the bit") {
  const Domain cube = make_cube_grid(3);
  const Field field = make_field("levy", cube);
  const std::vector<Vec3> seeds = sample_seeds(cube, field, 60, 37);
  const RestrictedDiagram rvd(Region::voi(cube), seeds);
  for (int p : {2, 4, 6}) {
    const LpEnergy e(field, p);
    std::vector<ConvexCell> pieces;
    for (int i = 0; i < rvd.size(); ++i) {
      rvd.cell(i, pieces);
      INFO("p = " << p << ", seed " << i);
      CHECK(e.energy(i, seeds, pieces) == e.integrate(i, seeds, pieces).energy);
    }
  }
}

TEST_CASE("for p = 2 and an isotropic M the facet terms cancel: skipping them keeps energy and gradient") {
  const Domain cube = make_cube_grid(3);
  const Field field = make_field("periodic", cube);  // M = rho^(1/2) I at p = 2
  const std::vector<Vec3> seeds = sample_seeds(cube, field, 80, 41);
  const Region region = Region::voi(cube);
  const Evaluation with = evaluate(region, LpEnergy(field, 2), seeds);
  const Evaluation without = evaluate(region, LpEnergy(field, 2, 1, FacetTerms::Cancel), seeds);
  CHECK(with.energy == without.energy);
  double scale = 0;
  for (const Vec3& g : with.gradient) scale = std::max(scale, g.norm());
  for (std::size_t i = 0; i < seeds.size(); ++i) CHECK((with.gradient[i] - without.gradient[i]).norm() <= 1e-9 * scale);
  CHECK_THROWS_AS(LpEnergy(field, 4, 1, FacetTerms::Cancel), std::invalid_argument);
}
