// The convex function f of an Optimal Voronoi Tessellation (Budninskiy et al.
// 2016): its Hessian is the anisotropy the cells follow (ovt.hpp).
#pragma once
#include <functional>
#include <string>

#include "cvtmesh/engine/domain.hpp"
#include "cvtmesh/engine/geometry.hpp"

namespace cvtmesh {

class ConvexFunction {
 public:
  using Value = std::function<double(const Vec3&)>;
  using Gradient = std::function<Vec3(const Vec3&)>;
  using Hessian = std::function<Mat3(const Vec3&)>;

  /// f with its gradient and Hessian where given; a missing one is taken by
  /// central differences (as the paper does), of f for the gradient (step
  /// 1e-5 of the length scale) and of the gradient for the Hessian (1e-4).
  ConvexFunction(std::string name, Value f, Gradient gradient = {}, Hessian hessian = {});

  double value(const Vec3& y) const { return f_(y); }
  Vec3 gradient(const Vec3& y) const;
  Mat3 hessian(const Vec3& y) const;
  const std::string& name() const { return name_; }
  /// The length over which f varies (the differences' steps scale with it).
  double length_scale() const { return length_scale_; }
  void set_length_scale(double length);
  /// Whether the gradient and the Hessian are exact (not differences).
  bool analytic() const { return bool(gradient_) && bool(hessian_); }
  /// The degree of f where it is a polynomial (every built-in), 0 where it is
  /// not or is not known. Up to 5, OVT's cubature of an unmodulated f is
  /// exact and eq. (16) alone is its gradient (ovt.hpp), which saves the
  /// cubature points' motion.
  int polynomial_degree() const { return polynomial_degree_; }
  void set_polynomial_degree(int degree);

 private:
  std::string name_;
  Value f_;
  Gradient gradient_;
  Hessian hessian_;
  double length_scale_ = 1;
  int polynomial_degree_ = 0;
};

/// A built-in function by name, the paper's (Fig. 4 and 10):
///   g1 = 4x^2 + y^2 + z^2,  g2 = x^4 + y^4 + z^4 + (x-3)^2 + (y-3)^2 + (z-3)^2,
///   g3 = x^2 + y^2 + z^4,   aspect:A = A^2 x^2 + y^2 + z^2 (cells A times longer along y and z than along x).
/// InputError naming the text for anything else.
ConvexFunction make_convex_function(const std::string& spec, const Domain& domain);

/// Throws InputError naming the point where f, its gradient or its Hessian
/// is not finite, or the Hessian is not positive semi-definite (f is not
/// convex), among the domain's points and tetrahedron centroids.
void check_convexity(const ConvexFunction& f, const Domain& domain);

}  // namespace cvtmesh
