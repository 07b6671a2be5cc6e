#include "cvtmesh/engine/cubature.hpp"

#include <cmath>
#include <functional>
#include <stdexcept>

namespace cvtmesh {

namespace {

double factorial(int k) {
  double f = 1;
  for (int i = 2; i <= k; ++i) f *= i;
  return f;
}

// Calls visit(beta) for every beta in N^parts with |beta| = total.
void compositions(int total, int parts, std::vector<int>& beta, int slot,
                  const std::function<void(const std::vector<int>&)>& visit) {
  if (slot == parts - 1) {
    beta[slot] = total;
    visit(beta);
    return;
  }
  for (int k = total; k >= 0; --k) {
    beta[slot] = k;
    compositions(total - k, parts, beta, slot + 1, visit);
  }
}

}  // namespace

SimplexRule grundmann_moeller(int dimension, int degree) {
  if (dimension < 1 || dimension > 3) throw std::invalid_argument("simplex dimension must be 1..3");
  const int s = degree <= 1 ? 0 : degree / 2;  // smallest s with 2s+1 >= degree
  const int d = 2 * s + 1;
  const int n = dimension;
  SimplexRule rule;
  rule.dimension = n;
  rule.degree = d;
  std::vector<int> beta(n + 1);
  for (int i = 0; i <= s; ++i) {
    const double denom = d + n - 2 * i;
    // Weight for the unit simplex of measure 1/n!, rescaled to sum to one.
    const double w = (i % 2 ? -1.0 : 1.0) * std::pow(2.0, -2 * s) * std::pow(denom, d) /
                     (factorial(i) * factorial(d + n - i)) * factorial(n);
    compositions(s - i, n + 1, beta, 0, [&](const std::vector<int>& b) {
      std::vector<double> lambda(n + 1);
      for (int j = 0; j <= n; ++j) lambda[j] = (2 * b[j] + 1) / denom;
      rule.barycentric.push_back(lambda);
      rule.weight.push_back(w);
    });
  }
  return rule;
}

}  // namespace cvtmesh
