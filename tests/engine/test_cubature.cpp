#include <catch2/catch.hpp>
#include <cmath>

#include "cvtmesh/engine/cubature.hpp"

using namespace cvtmesh;

namespace {
double factorial(int k) { return k <= 1 ? 1.0 : k * factorial(k - 1); }
}  // namespace

// int over the unit simplex of x^a y^b z^c = a! b! c! / (a+b+c+n)! (Dirichlet).
TEST_CASE("Grundmann-Moeller rules integrate monomials exactly on the tetrahedron") {
  for (int degree : {1, 3, 5, 7, 9, 11}) {
    const SimplexRule rule = grundmann_moeller(3, degree);
    CHECK(rule.degree == degree);
    for (int a = 0; a <= degree; ++a)
      for (int b = 0; a + b <= degree; ++b)
        for (int c = 0; a + b + c <= degree; ++c) {
          double q = 0;
          for (std::size_t k = 0; k < rule.weight.size(); ++k) {
            const auto& l = rule.barycentric[k];
            q += rule.weight[k] * std::pow(l[1], a) * std::pow(l[2], b) * std::pow(l[3], c);
          }
          q /= 6.0;  // measure of the unit tetrahedron
          const double exact = factorial(a) * factorial(b) * factorial(c) / factorial(a + b + c + 3);
          INFO("degree " << degree << " monomial " << a << b << c);
          CHECK(q == Approx(exact).epsilon(1e-11));
        }
  }
}

TEST_CASE("Grundmann-Moeller rules integrate monomials exactly on the triangle") {
  for (int degree : {1, 3, 5, 7, 9}) {
    const SimplexRule rule = grundmann_moeller(2, degree);
    for (int a = 0; a <= degree; ++a)
      for (int b = 0; a + b <= degree; ++b) {
        double q = 0;
        for (std::size_t k = 0; k < rule.weight.size(); ++k) {
          const auto& l = rule.barycentric[k];
          q += rule.weight[k] * std::pow(l[1], a) * std::pow(l[2], b);
        }
        q /= 2.0;
        CHECK(q == Approx(factorial(a) * factorial(b) / factorial(a + b + 2)).epsilon(1e-11));
      }
  }
}

TEST_CASE("a rule of degree d is not exact for degree d+1") {
  const SimplexRule rule = grundmann_moeller(3, 3);
  double q = 0;
  for (std::size_t k = 0; k < rule.weight.size(); ++k) q += rule.weight[k] * std::pow(rule.barycentric[k][1], 4);
  q /= 6.0;
  CHECK(std::abs(q - factorial(4) / factorial(7)) > 1e-6);
}

TEST_CASE("even degrees round up to the next odd rule") {
  CHECK(grundmann_moeller(3, 4).degree == 5);
  CHECK(grundmann_moeller(2, 2).degree == 3);
  CHECK(grundmann_moeller(3, 5).weight.size() == 15);
}
