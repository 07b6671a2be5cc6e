// The restricted energy of a merge, eq. (9):
//
//   f_restrict(xbar) = sum_{i in Vbar u V1} p_i(x_i) E_i(x),
//
// where only the junction seeds xbar move, the diagram is that of
// Vbar u V1 u V2 in the parent box, and the penalty of junction seed i is
//   p_i(x) = 1 + kappa ((|x - x_i^0| - r_i)_+ / h)^2     (1 inside its ball B_i),
// p = 1 for V1. Its gradient (Appendix A, eqs. 27-29), for j in Vbar:
//   df/dx_j = p_j (V_j + sum_k A_jk) - sum_k w_k B_jk + E_j grad p_j,
// with V_j the volume term (*) of Proposition 1, A_jk / B_jk the facet
// integrals of f_j / f_k (FacetTerm own / other), w_k = p_k for k in Vbar u V1
// and 0 for V2 (whose energies are not summed).
#pragma once
#include <vector>

#include "cvtmesh/engine/energy.hpp"
#include "cvtmesh/engine/evaluation.hpp"
#include "cvtmesh/merge/junction.hpp"

namespace cvtmesh {

class RestrictedEnergy {
 public:
  /// seeds: all merged seeds (copied locally: only Vbar u V1 u V2 are kept).
  /// kappa: penalty stiffness; h: the length that scales it.
  RestrictedEnergy(const Box& parent, const LpEnergy& energy, const std::vector<Vec3>& seeds,
                   const Junction& junction, double kappa, double h);

  /// moving: m positions of Vbar. Energy, gradient (m) and eq. (6) blocks scaled by p_j.
  Evaluation operator()(const std::vector<Vec3>& moving) const;
  std::vector<Vec3> initial() const;
  double penalty(int m, const Vec3& x) const;

 private:
  Box parent_;
  const LpEnergy& energy_;
  std::vector<Vec3> local_;  // Vbar first, then V1, then V2
  std::vector<Vec3> origin_;
  std::vector<double> radius_;
  int moving_, summed_;      // |Vbar|, |Vbar| + |V1|
  double kappa_, h_;
};

}  // namespace cvtmesh
