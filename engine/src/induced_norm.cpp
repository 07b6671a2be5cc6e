#include "cvtmesh/engine/induced_norm.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <array>
#include <cmath>

namespace cvtmesh {

namespace {

double power(double a, int k) {
  double t = 1;
  while (k-- > 0) t *= a;
  return t;
}

// f(x) = F(x) / G(x), F = sum_k (B x)_k^p, G = sum_k x_k^p (p even): the
// p-th power of ||B x||_p / ||x||_p, homogeneous of degree 0, with its
// gradient and Hessian, (F_ij - f G_ij - f_i G_j - f_j G_i) / G.
struct Ratio {
  double f;
  Vec3 grad;
  Mat3 hess;
};

double ratio_value(const Mat3& B, const Vec3& x, int p) {
  const Vec3 v = B * x;
  double F = 0, G = 0;
  for (int k = 0; k < 3; ++k) F += power(v[k], p), G += power(x[k], p);
  return F / G;
}

Ratio ratio(const Mat3& B, const Vec3& x, int p) {
  const Vec3 v = B * x;
  Vec3 v1, x1, v2, x2;  // |.|^(p-1) with sign, |.|^(p-2)
  for (int k = 0; k < 3; ++k) {
    v2[k] = power(v[k], p - 2), x2[k] = power(x[k], p - 2);
    v1[k] = v2[k] * v[k], x1[k] = x2[k] * x[k];
  }
  const double F = v1.dot(v), G = x1.dot(x);
  Ratio r;
  r.f = F / G;
  const Vec3 gF = p * B.transpose() * v1, gG = p * x1;
  r.grad = (gF - r.f * gG) / G;
  const Mat3 HF = p * (p - 1) * B.transpose() * v2.asDiagonal() * B;
  const Mat3 HG = (p * (p - 1) * x2).asDiagonal();
  r.hess = (HF - r.f * HG - r.grad * gG.transpose() - gG * r.grad.transpose()) / G;
  return r;
}

// Newton's method for the maximum of f on the unit sphere from x: in the
// tangent plane the Riemannian Hessian is T^T hess T (x . grad = 0 by
// homogeneity); where it is not negative definite, a step along the gradient
// to the maximum of the quadratic model (0.1 where it has none). Steps are
// at most 0.3 and halved until f does not fall. Returns f at the end.
double ascend(const Mat3& B, Vec3& x, int p) {
  x.normalize();
  Ratio r = ratio(B, x, p);
  for (int it = 0; it < 40; ++it) {
    const Vec3 a = std::abs(x.x()) < 0.6 ? Vec3::UnitX() : Vec3::UnitY();
    Eigen::Matrix<double, 3, 2> T;
    T.col(0) = (a - x * x.dot(a)).normalized();
    T.col(1) = x.cross(T.col(0));
    const Eigen::Vector2d g = T.transpose() * r.grad;
    if (g.norm() <= 1e-13 * r.f) break;
    const Eigen::Matrix2d H = T.transpose() * r.hess * T;
    const double det = H(0, 0) * H(1, 1) - H(0, 1) * H(1, 0);
    const bool newton = H(0, 0) < 0 && det > 0;  // negative definite
    Eigen::Vector2d s;
    if (newton) s = -Eigen::Vector2d(H(1, 1) * g[0] - H(0, 1) * g[1], H(0, 0) * g[1] - H(1, 0) * g[0]) / det;
    else {  // the maximum of the quadratic model along g, if it has one
      const double curvature = g.dot(H * g);
      s = curvature < 0 ? g * (g.squaredNorm() / -curvature) : g * (0.1 / g.norm());
    }
    if (newton && s.norm() < 1e-8) {  // quadratic convergence: the next error is below rounding
      x = (x + T * s).normalized();
      r = ratio(B, x, p);
      break;
    }
    if (s.norm() > 0.3) s *= 0.3 / s.norm();
    bool moved = false;
    for (int half = 0; half < 20; ++half, s *= 0.5) {
      const Vec3 y = (x + T * s).normalized();
      const Ratio ry = ratio(B, y, p);
      if (ry.f >= r.f) {
        x = y, r = ry, moved = true;
        break;
      }
    }
    if (!moved || s.norm() < 1e-16) break;
  }
  return r.f;
}

}  // namespace

InducedNorm induced_norm(const Mat3& A, int p) {
  const double scale = A.cwiseAbs().maxCoeff();  // no power over- or underflows
  if (!(scale > 0) || !std::isfinite(scale)) return {scale == 0 ? 0.0 : scale, Vec3::UnitX()};
  if (p == 2) {
    const Eigen::JacobiSVD<Mat3> svd(A, Eigen::ComputeFullV);
    return {svd.singularValues()[0], svd.matrixV().col(0)};
  }
  const Mat3 B = A / scale;
  // The axes and the face and body diagonals, up to sign (the norm is even),
  // and the three that reach the highest ratio are refined.
  static const std::array<Vec3, 13> start = {
      Vec3(1, 0, 0), Vec3(0, 1, 0),  Vec3(0, 0, 1), Vec3(1, 1, 0),  Vec3(1, -1, 0), Vec3(1, 0, 1),  Vec3(1, 0, -1),
      Vec3(0, 1, 1), Vec3(0, 1, -1), Vec3(1, 1, 1), Vec3(1, 1, -1), Vec3(1, -1, 1), Vec3(-1, 1, 1)};
  std::array<std::pair<double, int>, 13> ranked;
  for (int k = 0; k < 13; ++k) ranked[k] = {-ratio_value(B, start[k], p), k};
  std::partial_sort(ranked.begin(), ranked.begin() + 3, ranked.end());
  double best = -1;
  Vec3 best_x;
  for (int k = 0; k < 3; ++k) {
    Vec3 x = start[ranked[k].second];
    const double f = ascend(B, x, p);
    if (f > best) best = f, best_x = x;
  }
  double sum = 0;
  for (int k = 0; k < 3; ++k) sum += power(best_x[k], p);
  return {scale * std::pow(best, 1.0 / p), best_x / std::pow(sum, 1.0 / p)};
}

double induced_norm_derivative(const Mat3& A, const InducedNorm& n, const Mat3& dA, int p) {
  // d||v||_p = sum_k sign(v_k) |v_k|^(p-1) dv_k / ||v||_p^(p-1), v = A x, dv = dA x.
  const Vec3 v = A * n.x, dv = dA * n.x;
  double sum = 0;
  for (int k = 0; k < 3; ++k) sum += power(v[k], p);
  const double norm = std::pow(sum, 1.0 / p);
  if (!(norm > 0)) return 0;
  double d = 0;
  for (int k = 0; k < 3; ++k) d += power(v[k] / norm, p - 1) * dv[k];
  return d;
}

}  // namespace cvtmesh
