#include <catch2/catch.hpp>
#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "cvtmesh/engine/builtin_domains.hpp"
#include "cvtmesh/engine/error.hpp"
#include "cvtmesh/engine/field.hpp"
#include "cvtmesh/engine/induced_norm.hpp"

using namespace cvtmesh;

namespace {

Mat3 random_matrix(std::mt19937_64& rng) {
  std::normal_distribution<double> n;
  Mat3 A;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) A(i, j) = n(rng);
  return A;
}

double pnorm(const Vec3& v, int p) {
  return std::pow(std::pow(std::abs(v.x()), p) + std::pow(std::abs(v.y()), p) + std::pow(std::abs(v.z()), p), 1.0 / p);
}

// max ||A x||_p / ||x||_p over a Fibonacci sphere of n directions.
double sampled_norm(const Mat3& A, int p, int n) {
  double best = 0;
  const double golden = M_PI * (3 - std::sqrt(5.0));
  for (int k = 0; k < n; ++k) {
    const double z = 1 - (k + 0.5) * 2.0 / n, r = std::sqrt(1 - z * z);
    const Vec3 x(r * std::cos(golden * k), r * std::sin(golden * k), z);
    best = std::max(best, pnorm(A * x, p) / pnorm(x, p));
  }
  return best;
}

}  // namespace

TEST_CASE("the induced 2-norm is the largest singular value") {
  std::mt19937_64 rng(3);
  for (int t = 0; t < 20; ++t) {
    const Mat3 A = random_matrix(rng);
    const double sigma = Eigen::JacobiSVD<Mat3>(A).singularValues()[0];
    CHECK(induced_norm(A, 2).value == Approx(sigma).epsilon(1e-12));
  }
}

TEST_CASE("the induced p-norm of a diagonal matrix and of a rotation by 45 degrees") {
  for (int p : {4, 6, 8}) {
    CHECK(induced_norm(Vec3(0.5, -2, 1.5).asDiagonal().toDenseMatrix(), p).value == Approx(2).epsilon(1e-13));
    // The Hadamard matrix H / sqrt(2): ||.||_p = 2^(1/2 - 1/p) for p >= 2,
    // at x = (1, 1) / 2^(1/p); the third axis, kept, reaches only 1.
    const Mat3 R = Eigen::AngleAxisd(M_PI / 4, Vec3::UnitZ()).toRotationMatrix();
    CHECK(induced_norm(R, p).value == Approx(std::pow(2.0, 0.5 - 1.0 / p)).epsilon(1e-13));
  }
}

TEST_CASE("the induced p-norm is the maximum over a dense sampling of the sphere") {
  std::mt19937_64 rng(5);
  for (int p : {4, 6}) {
    for (int t = 0; t < 15; ++t) {
      const Mat3 A = random_matrix(rng);
      const InducedNorm n = induced_norm(A, p);
      const double sampled = sampled_norm(A, p, 200000);
      INFO("p = " << p << ", matrix " << t);
      CHECK(n.value >= sampled * (1 - 1e-13));
      CHECK(n.value <= sampled * (1 + 1e-4));  // the sampling's spacing, about 0.008 rad
      CHECK(pnorm(n.x, p) == Approx(1).epsilon(1e-13));
      CHECK(pnorm(A * n.x, p) == Approx(n.value).epsilon(1e-13));
    }
  }
}

TEST_CASE("the induced p-norm's derivative matches central differences") {
  std::mt19937_64 rng(7);
  for (int p : {2, 4, 6}) {
    for (int t = 0; t < 15; ++t) {
      const Mat3 A = random_matrix(rng), dA = random_matrix(rng);
      const double h = 1e-6;
      const double fd = (induced_norm(A + h * dA, p).value - induced_norm(A - h * dA, p).value) / (2 * h);
      INFO("p = " << p << ", matrix " << t);
      CHECK(induced_norm_derivative(A, induced_norm(A, p), dA, p) == Approx(fd).epsilon(1e-7).margin(1e-9));
    }
  }
}

TEST_CASE("with the p-norm normalisation, M's induced p-norm is rho^(1/p) as eq. (10) asks") {
  const Domain cube = make_cube_grid(2);
  for (const char* spec : {"radial", "well", "levy", "cylinder", "periodic-radial", "constant"}) {
    Field pnorm_field = make_field(spec, cube);
    pnorm_field.set_normalisation(Normalisation::InducedNorm);
    const Field max_field = make_field(spec, cube);
    for (const Vec3& y : {Vec3(0.3, 0.6, 0.2), Vec3(0.8, 0.1, 0.45), Vec3(0.52, 0.47, 0.9)}) {
      for (int p : {2, 4, 6}) {
        const FieldSample s = pnorm_field.sample(y, p), m = max_field.sample(y, p);
        INFO(spec << ", p = " << p);
        CHECK(induced_norm(s.M, p).value == Approx(std::pow(s.rho, 1.0 / p)).epsilon(1e-12));
        // The two normalisations differ by a scalar, equal for p = 2.
        const double c = s.M.norm() / m.M.norm();
        CHECK((s.M - c * m.M).norm() <= 1e-12 * s.M.norm());
        if (p == 2) CHECK(c == Approx(1).epsilon(1e-12));
      }
    }
  }
}

TEST_CASE("a field's derivative matches central differences of its matrix") {
  const Domain cube = make_cube_grid(2);
  // radial, well, levy and periodic-radial carry analytic frame derivatives; the
  // third point is 0.036 from the radial field's polar axis, where its frame turns fastest.
  for (Normalisation norm : {Normalisation::MaxMagnitude, Normalisation::InducedNorm}) {
    for (const char* spec : {"radial", "well", "levy", "cylinder", "periodic", "periodic-radial"}) {
      Field field = make_field(spec, cube);
      field.set_normalisation(norm);
      for (const Vec3& y : {Vec3(0.3, 0.6, 0.2), Vec3(0.8, 0.1, 0.45), Vec3(0.52, 0.47, 0.9)}) {
        const FieldJet jet = field.jet(y, 4);
        for (int m = 0; m < 3; ++m) {
          Vec3 a = y, b = y;
          a[m] += 1e-5;
          b[m] -= 1e-5;
          const Mat3 fd = (field.sample(a, 4).M - field.sample(b, 4).M) / 2e-5;
          INFO(spec << ", " << to_string(norm) << ", axis " << m);
          CHECK((jet.dM[m] - fd).norm() <= 1e-6 * std::max(1.0, fd.norm()));
        }
      }
    }
  }
}

TEST_CASE("a density's gradient, given, combined with its value or differenced, matches central differences") {
  const Domain cube = make_cube_grid(2);
  const Field periodic = make_field("periodic", cube);  // value and gradient from one call
  const auto rho = [&periodic](const Vec3& y) { return periodic.density(y); };
  Field differenced = Field::isotropic("differenced", rho);  // no gradient given
  differenced.set_length_scale(periodic.length_scale());
  for (const Vec3& y : {Vec3(0.3, 0.6, 0.2), Vec3(0.8, 0.1, 0.45), Vec3(0.52, 0.47, 0.9)}) {
    const DensityJet a = periodic.density_jet(y), b = differenced.density_jet(y);
    CHECK(a.rho == Approx(periodic.density(y)).epsilon(1e-14));  // the combined call gives the same value
    Vec3 fd;
    for (int m = 0; m < 3; ++m) {
      Vec3 u = y, v = y;
      u[m] += 1e-5;
      v[m] -= 1e-5;
      fd[m] = (rho(u) - rho(v)) / 2e-5;
    }
    CHECK((a.gradient - fd).norm() <= 1e-6 * fd.norm());
    CHECK((b.gradient - fd).norm() <= 1e-6 * fd.norm());
  }
  const auto frame = [](const Vec3&) { return Field::FrameJet{Mat3::Identity(), {Mat3::Zero(), Mat3::Zero(), Mat3::Zero()}}; };
  CHECK_THROWS_WITH(Field::framed("bare", rho, Field::DensityWithGradient{}, frame, Vec3::Ones()),
                    Catch::Contains("field 'bare'") && Catch::Contains("density's gradient"));
}

TEST_CASE("a density evaluated in batches equals the one evaluated point by point") {
  // BD's density through vector sines, cosines and exponentials: at points of
  // the box, just outside it and far away (large phases to reduce).
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> near(-0.2, 1.2), far(-300, 300);
  const Domain cube = make_cube_grid(2);
  const Field periodic = make_field("periodic", cube);
  std::vector<Vec3> y;
  for (int k = 0; k < 200; ++k) y.emplace_back(near(rng), near(rng), near(rng));
  for (int k = 0; k < 37; ++k) y.emplace_back(far(rng), far(rng), far(rng));
  std::vector<DensityJet> batch(y.size());
  periodic.density_jets(y.data(), y.size(), batch.data(), true);
  for (std::size_t k = 0; k < y.size(); ++k) {
    const DensityJet one = periodic.density_jet(y[k]);
    CHECK(batch[k].rho == Approx(one.rho).epsilon(1e-13));
    CHECK((batch[k].gradient - one.gradient).norm() <= 1e-13 * (1 + one.gradient.norm()));
  }
  // The fields whose density is Test 1's, framed: their jets in a batch equal those point by point.
  for (const char* spec : {"levy", "periodic-radial"}) {
    const Field framed = make_field(spec, cube);
    std::vector<FieldJet> jets(y.size());
    framed.jets(y.data(), y.size(), 4, jets.data());
    for (std::size_t k = 0; k < y.size(); ++k) {
      const FieldJet one = framed.jet(y[k], 4);
      CHECK((jets[k].value.M - one.value.M).norm() <= 1e-13 * one.value.M.norm());
      for (int m = 0; m < 3; ++m) CHECK((jets[k].dM[m] - one.dM[m]).norm() <= 1e-12 * (1 + one.dM[m].norm()));
    }
  }
  // Lloyd's density field keeps the batch; a density without one is evaluated point by point.
  const Field lloyd = periodic.density_field("density");
  std::vector<DensityJet> again(y.size());
  lloyd.density_jets(y.data(), y.size(), again.data(), true);
  for (std::size_t k = 0; k < y.size(); ++k) CHECK(again[k].rho == batch[k].rho);
  const Field plain = Field::isotropic("plain", [](const Vec3& p) { return 1 + p.squaredNorm(); });
  plain.density_jets(y.data(), 3, again.data(), false);
  CHECK(again[1].rho == 1 + y[1].squaredNorm());
  // The batch's values are checked as the single ones are.
  Field negative = Field::isotropic("negative", [](const Vec3&) { return -1.0; },
                                    [](const Vec3&) { return DensityJet{-1.0, Vec3::Zero()}; });
  negative.set_density_batch(
      [](const Vec3*, std::size_t n, DensityJet* out) { std::fill(out, out + n, DensityJet{-1.0, Vec3::Zero()}); });
  CHECK_THROWS_WITH(negative.density_jets(y.data(), 4, again.data(), true),
                    Catch::Contains("field 'negative'") && Catch::Contains("not positive"));
}

TEST_CASE("normalisations are named max and pnorm") {
  CHECK(parse_normalisation("max") == Normalisation::MaxMagnitude);
  CHECK(parse_normalisation("pnorm") == Normalisation::InducedNorm);
  CHECK_THROWS_AS(parse_normalisation("p-norm"), InputError);
  CHECK(std::string(to_string(Normalisation::InducedNorm)) == "pnorm");
}
