// The anisotropic Lp-CVT energy under a continuous field M(y):
//
//   f_CVT(x) = sum_i E_i,   E_i = int_{V_i} ||M(y) (y - x_i)||_p^p dy          eq. (1), (5)
//
// and its gradient (Proposition 1): a volume term and one term per bisector facet,
//
//   dE/dx_i = -p int_{V_i} M^T r^(p-1) dy,  r = M(y)(y - x_i)                  (*)
//           + sum_k int_{G_ik} (||M(z)(z-x_i)||_p^p - ||M(z)(z-x_k)||_p^p)
//                              (z - x_i) / |x_k - x_i| dz,
//
// with the block-diagonal Hessian approximation of eq. (6),
//   H_i = p (p-1) int_{V_i} M^T diag(r^(p-2)) M dy.
// With M = I and p = 2 this is f_CVT^cent (eq. 3); with M = sqrt(rho) I, f_CVT^dens (eq. 4).
// Facets on the region's boundary do not move with the seeds: no term.
#pragma once
#include <vector>

#include "cvtmesh/engine/convex_cell.hpp"
#include "cvtmesh/engine/cubature.hpp"
#include "cvtmesh/engine/field.hpp"

namespace cvtmesh {

/// Integrals over one restricted cell.
struct CellIntegrals {
  double energy = 0;
  Vec3 gradient = Vec3::Zero();
  Mat3 hessian = Mat3::Zero();  ///< eq. (6)
  double volume = 0;
  double mass = 0;              ///< int rho
  Vec3 moment = Vec3::Zero();   ///< int rho y (Lloyd: centroid = moment / mass)
  Vec3 centroid = Vec3::Zero(); ///< geometric centroid
  Mat3 covariance = Mat3::Zero(); ///< int (y-c)(y-c)^T / volume (shape ratio)
};

/// The two halves of a bisector facet's term in Proposition 1, seen from
/// seed i: own = int f_i(z) (z - x_i)/|x_k - x_i|, other = the same with f_k.
/// dE_i/dx_i gets +own, dE_k/dx_i gets -other (the restricted energy of
/// eq. (9) weighs them by different penalties, eqs. 27-29).
struct FacetTerm {
  int neighbour = -1;
  Vec3 own = Vec3::Zero();
  Vec3 other = Vec3::Zero();
};

/// Whether the facet terms of Proposition 1 are integrated. With p = 2 and M a
/// multiple of the identity, ||M(z)(z - x_i)||^2 = ||M(z)(z - x_k)||^2 on the
/// bisector (|z - x_i| = |z - x_k|): the two halves cancel, and Lloyd's f_dens
/// (eq. 4) skips them.
enum class FacetTerms { Integrate, Cancel };

class LpEnergy {
 public:
  /// p: even >= 2. The rules have degree p + margin (rounded up to odd) on
  /// cells and on facets: with margin 1, exact for a constant M (the cell
  /// integrand has degree p, the facet one p + 1) with a degree to spare on cells.
  /// FacetTerms::Cancel requires p = 2 (and is exact only for an isotropic M).
  LpEnergy(const Field& field, int p, int margin = 1, FacetTerms facet_terms = FacetTerms::Integrate);

  int p() const { return p_; }
  const Field& field() const { return field_; }

  /// seeds: all N seeds; pieces: seed i's restricted cell.
  /// facets: if given, receives one FacetTerm per bisector neighbour (none when they cancel).
  CellIntegrals integrate(int i, const std::vector<Vec3>& seeds, const std::vector<ConvexCell>& pieces,
                          std::vector<FacetTerm>* facets = nullptr) const;
  /// E_i alone (no gradient, facet terms or moments), equal to integrate's to the bit.
  double energy(int i, const std::vector<Vec3>& seeds, const std::vector<ConvexCell>& pieces) const;

 private:
  const Field& field_;
  int p_;
  FacetTerms facet_terms_;
  SimplexRule volume_rule_;
  SimplexRule facet_rule_;
};

}  // namespace cvtmesh
