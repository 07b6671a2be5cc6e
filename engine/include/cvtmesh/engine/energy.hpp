// The anisotropic Lp-CVT energy under a continuous field M(y):
//
//   f_CVT(x) = sum_i E_i,   E_i = int_{V_i} ||M(y) (y - x_i)||_p^p dy          eq. (1), (5)
//
// computed by cubature: each piece of a restricted cell is cut into tetrahedra
// T = (x_i, foot of x_i on a face's plane, an edge of that face), and
//
//   E_i^h = sum_T |T| sum_q w_q f_i(y_q),  y_q = sum_j l_qj v_j(T),  f_i(y) = ||M(y)(y - x_i)||_p^p.
//
// A uniform M is integrated exactly instead, over the fan of tetrahedra
// (x_i, a triangle of a face), from closed-form moments. A field sampled by
// the tetrahedron (FieldSampling, field.hpp) is taken as uniform on each of the
// cubature's tetrahedra T, equal to M(c_T) at the point c_T where a weight of
// degree p about the apex has its centroid, and T is integrated in closed form:
//
//   E_i^h = sum_T |T| C_p sum_k h_p(l_k(t_1), l_k(t_2), l_k(t_3)),  l(y) = M(c_T)(y - x_i),
//
// whose gradient adds the motion of c_T with T's vertices (dM/dy at c_T).
//
// The gradient is that of E^h itself, so that the line search sees the
// derivative of the number it minimises. The cell's vertices v are
// intersections of three planes (bisectors of x_i and a neighbour x_k, or
// fixed walls and VOI faces); when the seeds move, so do the bisector vertices,
// the fan's volumes and the cubature points with them:
//
//   dE_i^h/dx_j = [j = i] (sum_T |T| sum_q w_q df_i/dx_i(y_q) + dE_i^h/dc)  (volume, apex terms)
//               + sum_v (dE_i^h/dv) dv/dx_j,                                 (vertex terms)
//   df_i/dx_i = -p M^T r^(p-1),   df_i/dy = p M^T r^(p-1) + p [(dM/dy_m (y - x_i)) . r^(p-1)]_m,
//
// with r = M(y)(y - x_i) and c = x_i the apex of the tetrahedra. A vertex v on planes n_r . v = d_r (rows of A) moves
// by A dv = -dF/dx dx; for the bisector F = (x_k - x_i) . v - (|x_k|^2 - |x_i|^2)/2,
// dF/dx_i = x_i - v and dF/dx_k = v - x_k. With lambda = A^-T dE/dv the vertex
// gives  lambda_r (v - x_i)  to dE_i/dx_i and  -lambda_r (v - x_k)  to dE_i/dx_k.
// As the rule refines, the vertex terms tend to the facet terms of
// Proposition 1: int_{G_ik} (f_i - f_k)(z)(z - x_i)/|x_k - x_i| dz.
//
// The block-diagonal Hessian approximation of eq. (6) preconditions the solver:
//   H_i = p (p-1) int_{V_i} M^T diag(r^(p-2)) M dy.
// With M = I and p = 2 this is f_CVT^cent (eq. 3); with M = sqrt(rho) I, f_CVT^dens (eq. 4).
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "cvtmesh/engine/cell_energy.hpp"
#include "cvtmesh/engine/cubature.hpp"
#include "cvtmesh/engine/field.hpp"

namespace cvtmesh {

/// E_i of eq. (5) under the continuous field M(y).
class LpEnergy : public CellEnergy {
 public:
  /// p: even >= 2. The volume rule has degree p + margin (rounded up to odd):
  /// with margin 1 exact for a constant M, whose integrand has degree p.
  LpEnergy(const Field& field, int p, int margin = 1, Derivatives derivatives = Derivatives::Gradient,
           Moments moments = Moments::First);

  int p() const { return p_; }
  const Field& field() const { return field_; }

  CellIntegrals integrate(int i, const std::vector<Vec3>& seeds, const std::vector<ConvexCell>& pieces,
                          NeighbourList neighbours, Vec3* cross) const override;

 private:
  const Field& field_;
  int p_;
  Derivatives derivatives_;
  Moments moments_;
  SimplexRule volume_rule_;
  bool per_tetrahedron_;  ///< the field sampled once per fan tetrahedron (Field::resolved_sampling)
  bool frame_per_tetrahedron_;  ///< its frame and magnitudes once per fan tetrahedron, the density by cubature
  double isotropic_scale_ = 0;  ///< s where M^T M = s I everywhere and p = 2, else 0
};

/// E_i where M is constant on each piece of the cell: piece k's M and rho are
/// sample[k]. Closed-form moments (exact), vertex terms for the derivatives,
/// as LpEnergy integrates a uniform field.
CellIntegrals integrate_piecewise_uniform(int i, const std::vector<Vec3>& seeds, const std::vector<ConvexCell>& pieces,
                                          const FieldSample* sample, int p, Derivatives derivatives, Moments moments,
                                          NeighbourList neighbours, Vec3* cross);

/// The continuous Lp-CVT energy of the paper: LpEnergy at every p, and
/// Lloyd on the field's density.
class LpModel : public EnergyModel {
 public:
  /// margin: the cubature's degree above p (see LpEnergy). Keeps a reference to field.
  explicit LpModel(const Field& field, int margin = 1);
  std::string name() const override { return "lp-cvt"; }
  std::unique_ptr<CellEnergy> lloyd() const override;
  /// A uniform anisotropy's metric M^T M (metric_lloyd.hpp).
  std::optional<Mat3> lloyd_metric(const Region& region) const override;

 protected:
  std::unique_ptr<CellEnergy> make(int p, Derivatives derivatives, Moments moments) const override;

 private:
  const Field& field_;
  Field density_;  // M = sqrt(rho) I (a uniform field has rho = 1: closed form)
  int margin_;
};

}  // namespace cvtmesh
