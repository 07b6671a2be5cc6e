// The restricted energy of a merge, eq. (9):
//
//   f_restrict(xbar) = sum_{i in Vbar u V1} p_i(x_i) E_i(x),
//
// where only the junction seeds xbar move, the diagram is that of
// Vbar u V1 u V2 in the parent box, and the penalty of junction seed i is
//   p_i(x) = 1 + kappa ((|x - x_i^0| - r_i)_+ / h)^2     (1 inside its ball B_i),
// p = 1 for V1. Its gradient, for j in Vbar,
//   df/dx_j = p_j dE_j/dx_j + sum_{i in Vbar u V1, i != j} p_i dE_i/dx_j + E_j grad p_j,
// takes the derivatives of the cubature energies (energy.hpp); the facet
// integrals of Appendix A (eqs. 27-29) are the limit of their vertex terms.
// V2 only shapes the diagram: its energies are not summed.
#pragma once
#include <vector>

#include "cvtmesh/engine/cell_energy.hpp"
#include "cvtmesh/engine/evaluation.hpp"
#include "cvtmesh/merge/junction.hpp"

namespace cvtmesh {

class RestrictedEnergy {
 public:
  /// seeds: all merged seeds (copied locally: only Vbar u V1 u V2 are kept).
  /// kappa: penalty stiffness; h: the length that scales it.
  RestrictedEnergy(const Box& parent, const CellEnergy& energy, const std::vector<Vec3>& seeds,
                   const Junction& junction, double kappa, double h);

  /// moving: m positions of Vbar. Energy, gradient (m) and eq. (6) blocks scaled by p_j.
  Evaluation operator()(const std::vector<Vec3>& moving) const;
  std::vector<Vec3> initial() const;
  double penalty(int m, const Vec3& x) const;

 private:
  Box parent_;
  const CellEnergy& energy_;
  std::vector<Vec3> local_;  // Vbar first, then V1, then V2
  std::vector<Vec3> origin_;
  std::vector<double> radius_;
  int moving_, summed_;      // |Vbar|, |Vbar| + |V1|
  double kappa_, h_;
};

}  // namespace cvtmesh
