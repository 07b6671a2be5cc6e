// Basic geometric types shared by every stage.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <vector>

namespace cvtmesh {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

/// Axis-aligned box [lo, hi].
struct Box {
  Vec3 lo = Vec3::Zero();
  Vec3 hi = Vec3::Ones();
  double volume() const { return (hi - lo).prod(); }
  Vec3 center() const { return 0.5 * (lo + hi); }
  double diagonal() const { return (hi - lo).norm(); }
  bool contains(const Vec3& y) const {
    return (y.array() >= lo.array()).all() && (y.array() <= hi.array()).all();
  }
  bool overlaps(const Box& o) const {
    return (lo.array() <= o.hi.array()).all() && (o.lo.array() <= hi.array()).all();
  }
  void extend(const Vec3& y) {
    lo = lo.cwiseMin(y);
    hi = hi.cwiseMax(y);
  }
  static Box empty() {
    Box b;
    b.lo = Vec3::Constant(1e300);
    b.hi = Vec3::Constant(-1e300);
    return b;
  }
};

/// Half-space n.y <= d (n need not be unit).
struct Plane {
  Vec3 n = Vec3::UnitX();
  double d = 0.0;
  double eval(const Vec3& y) const { return n.dot(y) - d; }
  /// The orthogonal projection of y on the plane n.y = d.
  Vec3 foot(const Vec3& y) const { return y - (eval(y) / n.squaredNorm()) * n; }
};

/// The bisector half-space of seed xi against seed xk: points closer to xi.
inline Plane bisector(const Vec3& xi, const Vec3& xk) {
  const Vec3 n = xk - xi;
  return Plane{n, 0.5 * n.dot(xk + xi)};
}

inline double tet_volume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return (b - a).dot((c - a).cross(d - a)) / 6.0;
}

}  // namespace cvtmesh
