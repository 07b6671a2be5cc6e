// Cubature rules on simplices.
//
// Grundmann & Moeller, "Invariant integration formulas for the n-simplex by
// combinatorial methods", SIAM J. Numer. Anal. 15 (1978): for s >= 0 the rule
//   Q_s f = sum_{i=0..s} (-1)^i 2^{-2s} (d+n-2i)^d / (i! (d+n-i)!)
//           * sum_{|beta| = s-i} f( sum_j (2 beta_j + 1)/(d+n-2i) v_j ),   d = 2s+1,
// integrates every polynomial of degree <= 2s+1 exactly on the n-simplex.
// The rules are generated, not tabulated, and tests check them on monomials.
#pragma once
#include <vector>

namespace cvtmesh {

/// A rule on the n-simplex: barycentric points and weights summing to 1
/// (multiply by the simplex's measure).
struct SimplexRule {
  int dimension = 3;
  int degree = 1;
  std::vector<std::vector<double>> barycentric;  ///< #points by (dimension+1)
  std::vector<double> weight;                    ///< #points
};

/// The Grundmann-Moeller rule of the smallest odd degree >= `degree` on the
/// `dimension`-simplex (dimension 2 or 3).
SimplexRule grundmann_moeller(int dimension, int degree);

}  // namespace cvtmesh
