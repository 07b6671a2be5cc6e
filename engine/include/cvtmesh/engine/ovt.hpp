// Optimal Voronoi Tessellations (Budninskiy et al. 2016), a second energy of
// the engine. Given a convex f, site x_i carries the tangent plane
//   T_i(y) = f(x_i) + grad f(x_i) . (y - x_i),
// and the cells minimising the approximation error
//   E_OVT = sum_i int_{V_i} rho(y) (f(y) - T_i(y)) dy                 eq. (11), (22)
// are those where T_i is the largest tangent plane: the power diagram of the
// shifted, weighted sites (eq. 13)
//   p_i = grad f(x_i) / 2,   w_i = |grad f(x_i)|^2 / 4 + f(x_i) - grad f(x_i) . x_i,
// since |y - p_i|^2 - w_i = |y|^2 - T_i(y). A strictly convex f keeps x_i in its
// cell (T_i(x_i) = f(x_i) > T_j(x_i)), so no site is hidden.
//
// The cells' boundaries are where two tangent planes meet, so moving them
// changes E_OVT only to second order (the integrand is continuous across
// them) and the exact integral's gradient is the cell's own term alone:
//   dE/dx_i = - int_{V_i} rho Hess f(x_i) (y - x_i) dy = Hess f(x_i) (m_i x_i - int_{V_i} rho y),   eq. (16)
// (m_i = int_{V_i} rho); the optimum puts each site at its cell's rho-weighted
// barycentre, which Lloyd's iteration does. m_i Hess f(x_i) is the block that
// preconditions the descent (the second derivative of E_OVT in x_i with the
// cell held fixed).
//
// The integrals are cubature of degree 5 on the fan of tetrahedra from x_i
// and its feet on the faces' planes: exact for rho = 1 and f a polynomial of
// degree up to 5 (every built-in function, ConvexFunction::polynomial_degree),
// where eq. (16) is the gradient of the energy computed. Elsewhere (a density
// modulation, a user's f) the gradient returned is the derivative of the
// cubature energy itself: eq. (16)'s term plus the motion of the cubature
// points with the cells, whose share the exact integral cancels.
#pragma once
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "cvtmesh/engine/cell_energy.hpp"
#include "cvtmesh/engine/convex_function.hpp"
#include "cvtmesh/engine/field.hpp"
#include "cvtmesh/engine/region.hpp"

namespace cvtmesh {

/// The weighted sites (p_i, w_i) of eq. (13) at the seeds x_i.
PowerSites ovt_sites(const ConvexFunction& f, const std::vector<Vec3>& seeds);

class OvtModel : public EnergyModel {
 public:
  /// Keeps a reference to f. rho: the modulation of eq. (22), 1 if empty.
  explicit OvtModel(const ConvexFunction& f, Field::Scalar rho = {});
  std::string name() const override { return "ovt"; }
  /// The same energy: OVT's Lloyd moves sites to the rho-weighted barycentres.
  std::unique_ptr<CellEnergy> lloyd() const override;
  /// eq. (13) at the seeds.
  std::optional<PowerSites> power_sites(const std::vector<Vec3>& seeds) const override { return ovt_sites(f_, seeds); }

  const ConvexFunction& function() const { return f_; }
  /// rho(y), 1 where no modulation was given.
  double density(const Vec3& y) const { return rho_ ? rho_(y) : 1.0; }
  /// Whether a modulation rho was given.
  bool modulated() const { return bool(rho_); }
  /// grad rho at y, where rho = density(y), by differences; zero where no modulation was given.
  Vec3 density_gradient(const Vec3& y, double rho) const;
  /// The Lp-CVT field (p = 2, isotropic) whose optimal cells have the sizes
  /// of OVT's, |V| ~ (rho^3 det Hess f)^(-1/5) (eq. 24): density
  /// rho (det Hess f)^(1/3), for drawing the first seeds and for sharing
  /// them between the hierarchy's boxes (seed_density).
  Field size_field() const;

 protected:
  /// OVT has no power: p must be 2.
  std::unique_ptr<CellEnergy> make(int p, Derivatives derivatives, Moments moments) const override;

 private:
  const ConvexFunction& f_;
  Field::Scalar rho_;
};

/// The combinatorially regular triangulation T (Fig. 3): the regular
/// triangulation of the sites (p_i, w_i) with its connectivity carried over to
/// the seeds x_i, cleaned at the boundary: a tetrahedron is kept when its dual
/// vertex, where its four cells meet, lies in the region. Oriented as in the
/// regular triangulation; the paper proves T embedded (no tetrahedron inverted).
std::vector<std::array<int, 4>> ovt_dual_triangulation(const ConvexFunction& f, const std::vector<Vec3>& seeds,
                                                       const Region& region);

/// rho of eq. (25), (det Hess f)^(-1/3) h^(-5), under which OVT's cells have
/// the sizes of the sizing field h (|V| ~ h^3).
Field::Scalar ovt_sizing_density(const ConvexFunction& f, Field::Scalar h);

}  // namespace cvtmesh
