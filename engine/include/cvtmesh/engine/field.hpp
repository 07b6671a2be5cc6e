// Density and anisotropy fields.
//
// eq. (10): M(y) = rho(y)^(1/p) D(y) P(y) / ||D(y) P(y)||_p, D = diag(mu_1, mu_2, mu_3),
// P an orthogonal frame whose rows are the cell axes. The normalisation uses
// ||D P|| := max_k mu_k, which is the induced p-norm exactly for p = 2 and for
// axis-aligned frames; the induced p-norm of a rotated matrix is neither smooth
// in the rotation nor cheap (an iterative solve at every cubature point), and
// any scalar normalisation only rescales the density.
#pragma once
#include <functional>
#include <memory>
#include <string>

#include "cvtmesh/engine/domain.hpp"
#include "cvtmesh/engine/geometry.hpp"

namespace cvtmesh {

/// The field at a point for a given power p.
struct FieldSample {
  double rho = 1;           ///< density
  Mat3 M = Mat3::Identity();  ///< anisotropy matrix of eq. (5)
};

class Field {
 public:
  using Scalar = std::function<double(const Vec3&)>;
  using Frame = std::function<Mat3(const Vec3&)>;
  using Magnitudes = std::function<Vec3(const Vec3&)>;
  using Matrix = std::function<Mat3(const Vec3&, int p)>;

  /// eq. (10) from a density, a frame (rows: orthonormal axes) and magnitudes.
  Field(std::string name, Scalar rho, Frame frame, Magnitudes mu);
  /// A user matrix field M(y, p) directly, with the density used for sampling and Lloyd.
  Field(std::string name, Scalar rho, Matrix M);

  FieldSample sample(const Vec3& y, int p) const;
  double density(const Vec3& y) const { return rho_(y); }
  const std::string& name() const { return name_; }

 private:
  std::string name_;
  Scalar rho_;
  Frame frame_;
  Magnitudes mu_;
  Matrix matrix_;
};

/// A built-in field by spec: iso, constant, radial[:cx,cy,cz], levy, cylinder,
/// periodic. `domain` supplies the default centre (its bounding-box centre).
Field make_field(const std::string& spec, const Domain& domain);

/// The density of seeds at the optimum of the Lp energy, up to a constant:
/// a cell of volume v at y costs about |det M(y)|^(p/3) v^(1+p/3), and
/// minimising the sum at a fixed number of cells gives seeds per volume
/// proportional to |det M(y)|^(p/(p+3)) (rho^(3/(p+3)) for M = rho^(1/p) I).
/// The hierarchical method shares seeds between boxes by its integral.
double seed_density(const Field& field, const Vec3& y, int p);

/// int over the VOI of seed_density (cubature of degree 3 per tetrahedron).
double integrate_seed_density(const Field& field, const Domain& domain, int p);

/// Throws InputError when rho <= 0 or M is non-finite or singular at any of
/// the domain's points and tetrahedron centroids.
void validate_field(const Field& field, const Domain& domain, int p);

}  // namespace cvtmesh
