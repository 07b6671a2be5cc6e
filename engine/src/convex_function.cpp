#include "cvtmesh/engine/convex_function.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <sstream>

#include "cvtmesh/engine/error.hpp"

namespace cvtmesh {

ConvexFunction::ConvexFunction(std::string name, Value f, Gradient gradient, Hessian hessian)
    : name_(std::move(name)), f_(std::move(f)), gradient_(std::move(gradient)), hessian_(std::move(hessian)) {
  if (!f_) throw InputError("convex function '" + name_ + "': no value given");
}

void ConvexFunction::set_length_scale(double length) {
  if (!(length > 0) || !std::isfinite(length))
    throw InputError("convex function '" + name_ + "': the length scale must be positive and finite");
  length_scale_ = length;
}

Vec3 ConvexFunction::gradient(const Vec3& y) const {
  if (gradient_) return gradient_(y);
  const double h = 1e-5 * length_scale_;
  Vec3 g;
  for (int m = 0; m < 3; ++m) {
    Vec3 a = y, b = y;
    a[m] += h, b[m] -= h;
    g[m] = (f_(a) - f_(b)) / (2 * h);
  }
  return g;
}

Mat3 ConvexFunction::hessian(const Vec3& y) const {
  if (hessian_) return hessian_(y);
  const double h = 1e-4 * length_scale_;
  Mat3 H;
  for (int m = 0; m < 3; ++m) {
    Vec3 a = y, b = y;
    a[m] += h, b[m] -= h;
    H.col(m) = (gradient(a) - gradient(b)) / (2 * h);
  }
  return 0.5 * (H + H.transpose());
}

void ConvexFunction::set_polynomial_degree(int degree) {
  if (degree < 0) throw InputError("convex function '" + name_ + "': a polynomial degree must be >= 0");
  polynomial_degree_ = degree;
}

ConvexFunction make_convex_function(const std::string& spec, const Domain& domain) {
  auto of_degree = [](int degree, ConvexFunction f) {
    f.set_polynomial_degree(degree);
    return f;
  };
  auto built = [&]() -> ConvexFunction {
    if (spec == "g1")
      return of_degree(2, ConvexFunction(
          spec, [](const Vec3& y) { return 4 * y.x() * y.x() + y.y() * y.y() + y.z() * y.z(); },
          [](const Vec3& y) { return Vec3(8 * y.x(), 2 * y.y(), 2 * y.z()); },
          [](const Vec3&) { return Mat3(Vec3(8, 2, 2).asDiagonal()); }));
    if (spec == "g2") {
      const Vec3 c(3, 3, 3);
      return of_degree(4, ConvexFunction(
          spec, [c](const Vec3& y) { return y.array().square().square().sum() + (y - c).squaredNorm(); },
          [c](const Vec3& y) { return Vec3(4 * y.array().cube().matrix() + 2 * (y - c)); },
          [](const Vec3& y) { return Mat3((12 * y.array().square() + 2).matrix().asDiagonal()); }));
    }
    if (spec == "g3")
      return of_degree(4, ConvexFunction(
          spec, [](const Vec3& y) { return y.x() * y.x() + y.y() * y.y() + y.z() * y.z() * y.z() * y.z(); },
          [](const Vec3& y) { return Vec3(2 * y.x(), 2 * y.y(), 4 * y.z() * y.z() * y.z()); },
          [](const Vec3& y) { return Mat3(Vec3(2, 2, 12 * y.z() * y.z()).asDiagonal()); }));
    if (spec.rfind("aspect:", 0) == 0) {
      std::istringstream in(spec.substr(7));
      double a = 0;
      if (!(in >> a) || !(in >> std::ws).eof() || !(a > 0) || !std::isfinite(a))
        throw InputError("convex function '" + spec + "': aspect:A needs a positive number A");
      const double a2 = a * a;
      return of_degree(2, ConvexFunction(
          spec, [a2](const Vec3& y) { return a2 * y.x() * y.x() + y.y() * y.y() + y.z() * y.z(); },
          [a2](const Vec3& y) { return Vec3(2 * a2 * y.x(), 2 * y.y(), 2 * y.z()); },
          [a2](const Vec3&) { return Mat3(Vec3(2 * a2, 2, 2).asDiagonal()); }));
    }
    throw InputError("unknown convex function '" + spec + "' (expected g1, g2, g3 or aspect:A)");
  };
  ConvexFunction f = built();
  if (domain.diagonal() > 0) f.set_length_scale(domain.diagonal());
  return f;
}

void check_convexity(const ConvexFunction& f, const Domain& domain) {
  auto check = [&](const Vec3& y) {
    auto reject = [&](const std::string& what) {
      std::ostringstream at;
      at << "convex function '" << f.name() << "': " << what << " at (" << y.x() << ", " << y.y() << ", " << y.z()
         << ")";
      throw InputError(at.str());
    };
    if (!std::isfinite(f.value(y)) || !f.gradient(y).allFinite()) reject("the value or gradient is not finite");
    const Mat3 H = f.hessian(y);
    if (!H.allFinite()) reject("the Hessian is not finite");
    const Vec3 ev = Eigen::SelfAdjointEigenSolver<Mat3>(H).eigenvalues();
    // Semi-definite is convex (g3 is flat in z on z = 0); a negative
    // eigenvalue beyond the differences' rounding is not.
    if (!(ev.maxCoeff() > 0) || ev.minCoeff() < -1e-8 * ev.maxCoeff())
      reject("the Hessian is not positive semi-definite (eigenvalues " + std::to_string(ev[0]) + ", " +
             std::to_string(ev[1]) + ", " + std::to_string(ev[2]) + "): f is not convex");
  };
  for (const Vec3& y : domain.points()) check(y);
  for (std::size_t t = 0; t < domain.tets().size(); ++t) {
    const auto c = domain.tet_corners(static_cast<int>(t));
    check(0.25 * (c[0] + c[1] + c[2] + c[3]));
  }
}

}  // namespace cvtmesh
