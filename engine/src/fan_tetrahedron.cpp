#include "fan_tetrahedron.hpp"

#include <cmath>

namespace cvtmesh::fan_tetrahedron {

namespace {

// Componentwise r^n for even n >= 0.
Eigen::Array3d even_power(const Eigen::Array3d& r, int n) {
  const Eigen::Array3d sq = r * r;
  Eigen::Array3d out = Eigen::Array3d::Ones();
  for (int k = 0; k < n; k += 2) out *= sq;
  return out;
}

// The rule's points in tetrahedron t, all at once for the field's batches; returns their count.
std::size_t cubature_points(const SimplexRule& rule, const Vec3 t[4], std::vector<Vec3>& points) {
  const std::size_t n = rule.weight.size();
  points.resize(n);
  for (std::size_t pt = 0; pt < n; ++pt) {
    const auto& l = rule.barycentric[pt];
    points[pt] = l[0] * t[0] + l[1] * t[1] + l[2] * t[2] + l[3] * t[3];
  }
  return n;
}

// The components r of M (y - x_i) at a point, raised: r^(p-2), r^(p-1) and
// sum_k r_k^p (componentwise, p even).
struct Powers {
  Eigen::Array3d r2, r1;
  double sum;
};
Powers powers(const Eigen::Array3d& r, int p) {
  Powers out;
  out.r2 = even_power(r, p - 2);
  out.r1 = out.r2 * r;
  out.sum = (out.r1 * r).sum();
  return out;
}

// A cubature point's share of a cell's integrals: the integrand f and the
// density rho at y (dy = y - x_i), the point's weight w.
void add_point(CellSums& sums, double w, double f, double rho, const Vec3& y, const Vec3& dy, bool second) {
  CellIntegrals& out = sums.out;
  out.energy += w * f;
  out.volume += w;
  out.mass += w * rho;
  out.moment += (w * rho) * y;
  sums.first_moment += w * dy;
  if (second) sums.second_moment.noalias() += (w * dy) * dy.transpose();
}

}  // namespace

// A varying field: the rule's points, with the field's derivative for df/dy.
void cubature_tet(const Field& field, const SimplexRule& rule, int p, const Vec3& xi, const Vec3 t[4], double vol,
                  bool gradient, bool second, CellSums& sums, cell_motion::TetTerms& terms) {
  CellIntegrals& out = sums.out;
  thread_local std::vector<Vec3> points;
  thread_local std::vector<FieldJet> jets;
  const std::size_t n = cubature_points(rule, t, points);
  jets.resize(n);
  if (gradient) field.jets(points.data(), n, p, jets.data());
  else
    for (std::size_t pt = 0; pt < n; ++pt) jets[pt].value = field.sample(points[pt], p);
  for (std::size_t pt = 0; pt < n; ++pt) {
    const auto& l = rule.barycentric[pt];
    const Vec3& y = points[pt];
    const FieldJet& jet = jets[pt];
    const Mat3& M = jet.value.M;
    const double w = vol * rule.weight[pt];
    const Vec3 dy = y - xi;
    const Powers r = powers((M * dy).array(), p);
    const double f = r.sum;
    add_point(sums, w, f, jet.value.rho, y, dy, second);
    if (!gradient) continue;
    const Vec3 u = M.transpose() * r.r1.matrix();
    out.gradient -= (w * p) * u;  // df/dx_i
    const Mat3 DM = (r.r2 * (w * p * (p - 1))).matrix().asDiagonal() * M;
    out.hessian.noalias() += M.transpose() * DM;  // eq. (6)
    Vec3 g = p * u;                                // df/dy
    for (int m = 0; m < 3; ++m) g[m] += p * (jet.dM[m] * dy).dot(r.r1.matrix());
    terms.sum_f += rule.weight[pt] * f;
    for (int j = 0; j < 4; ++j) terms.dfdy[j] += (rule.weight[pt] * l[j]) * g;
  }
}

namespace {

// The density at every cubature point, times |A (y - x_i)|_p^p for a frame
// and magnitudes A sampled once per tetrahedron (Framed), or times
// |y - x_i|_p^p for an isotropic field (A = I, no frame to move).
template <bool Framed>
void density_weighted_tet(const Field& field, const FieldJet* frame, const SimplexRule& rule, int p, const Vec3& xi,
                          const Vec3 t[4], double vol, bool gradient, bool second, CellSums& sums,
                          cell_motion::TetTerms& terms) {
  CellIntegrals& out = sums.out;
  thread_local std::vector<Vec3> points;
  thread_local std::vector<DensityJet> density;
  const std::size_t n = cubature_points(rule, t, points);
  density.resize(n);
  field.density_jets(points.data(), n, density.data(), gradient);
  Vec3 q = Vec3::Zero();                              // dE_T/dc / |T|
  Eigen::Array3d curvature = Eigen::Array3d::Zero();  // int p (p - 1) rho r^(p-2)
  for (std::size_t pt = 0; pt < n; ++pt) {
    const auto& l = rule.barycentric[pt];
    const Vec3& y = points[pt];
    const DensityJet& d = density[pt];
    const double w = vol * rule.weight[pt];
    const Vec3 dy = y - xi;
    Vec3 z = dy;  // r = A (y - x_i)
    if constexpr (Framed) z = frame->value.M * dy;
    const Powers r = powers(z.array(), p);
    const double f = d.rho * r.sum;
    add_point(sums, w, f, d.rho, y, dy, second);
    if (!gradient) continue;
    Vec3 u = d.rho * r.r1.matrix();
    if constexpr (Framed) u = d.rho * (frame->value.M.transpose() * r.r1.matrix());
    out.gradient -= (w * p) * u;  // df/dx_i at fixed A
    if constexpr (Framed) curvature += r.r2 * (w * p * (p - 1) * d.rho);
    else out.hessian.diagonal() += (r.r2 * (w * p * (p - 1) * d.rho)).matrix();  // eq. (6)
    const Vec3 g = p * u + r.sum * d.gradient;  // df/dy at fixed A
    terms.sum_f += rule.weight[pt] * f;
    for (int j = 0; j < 4; ++j) terms.dfdy[j] += (rule.weight[pt] * l[j]) * g;
    if constexpr (Framed)
      for (int m = 0; m < 3; ++m) q[m] += rule.weight[pt] * p * d.rho * (frame->dM[m] * dy).dot(r.r1.matrix());
  }
  if constexpr (Framed) {
    if (!gradient) return;
    const Mat3& A = frame->value.M;
    out.hessian.noalias() += A.transpose() * curvature.matrix().asDiagonal() * A;  // eq. (6)
    const double kappa = (p + 3.0) / (p + 4.0);
    terms.dfdy[0] += (1 - kappa) * q;
    for (int j = 1; j < 4; ++j) terms.dfdy[j] += (kappa / 3) * q;
  }
}

}  // namespace

// An isotropic field, M = rho^(1/p) I (eq. 10 with D P = I): the integrand
// |M (y - x_i)|_p^p = rho(y) sum_k (y - x_i)_k^p needs neither M nor its
// root, and df/dy = p rho (y - x_i)^(p-1) + grad(rho) sum_k (y - x_i)_k^p.
void cubature_tet_isotropic(const Field& field, const SimplexRule& rule, int p, const Vec3& xi, const Vec3 t[4],
                            double vol, bool gradient, bool second, CellSums& sums, cell_motion::TetTerms& terms) {
  density_weighted_tet<false>(field, nullptr, rule, p, xi, t, vol, gradient, second, sums, terms);
}

// A fan tetrahedron T = (x_i, a, b, d) under the frame and magnitudes
// sampled once, A = A(c) at sample_point (as sampled_tet's c), and the
// density at every point: f(y) = rho(y) |A (y - x_i)|_p^p, the same as
// cubature_tet's |M (y - x_i)|_p^p with M = rho^(1/p) A. At fixed A,
// df/dy = p rho A^T r^(p-1) + grad(rho) sum_k r_k^p (r = A (y - x_i)); A moves
// with c, q_m = sum_q w_q p rho (dA/dy_m (y - x_i)) . r^(p-1), and
// dc/dt_j = kappa / 3 (j = 1..3), dc/dx_i = 1 - kappa.
void frame_sampled_tet(const Field& field, const FieldJet& frame, const SimplexRule& rule, int p, const Vec3& xi,
                       const Vec3 t[4], double vol, bool gradient, bool second, CellSums& sums,
                       cell_motion::TetTerms& terms) {
  density_weighted_tet<true>(field, &frame, rule, p, xi, t, vol, gradient, second, sums, terms);
}

namespace {

// A fan tetrahedron T = (x_i, a, b, d) under the field sampled once, at
// c = x_i + kappa ((a + b + d) / 3 - x_i), kappa = (p + 3) / (p + 4): the
// centroid of a weight homogeneous of degree p about the apex, where the
// integrand's mass lies, so that the first-order error of sampling M there
// nearly cancels. With M = M(c) each l_k(y) = (M (y - x_i))_k is linear and
// vanishes at the apex, so with z_j = l_k(t_j), j = 1..3 (as uniform_piece):
//   E_T = |T| S,  S = C_p sum_k h_p(z_k),  dS/dz_j = C_p sum_t z_j^t h_(p-1-t)(z),
// and dS/dt_j = M^T dS/dz_j + q dc/dt_j, q_m = sum_j dS/dz_j . (dM/dy_m (t_j - x_i)),
// dc/dt_j = kappa / 3 (j = 1..3), dc/dx_i = 1 - kappa.
template <int P>
void sampled_tet(const FieldJet& jet, int p_given, const Vec3 t[4], double vol, bool gradient, bool second,
                 CellSums& sums, cell_motion::TetTerms& terms) {
  const int p = P > 0 ? P : p_given;
  const Mat3& M = jet.value.M;
  const double cp = 6.0 / ((p + 1.0) * (p + 2.0) * (p + 3.0));
  const double cp2 = 6.0 / ((p - 1.0) * p * (p + 1.0));
  const Vec3 w[3] = {t[1] - t[0], t[2] - t[0], t[3] - t[0]};
  const Vec3 z[3] = {M * w[0], M * w[1], M * w[2]};
  double S = 0;
  Vec3 dz[3] = {Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  Vec3 hessian_weight;
  for (int k = 0; k < 3; ++k) {
    const double zk[3] = {z[0][k], z[1][k], z[2][k]};
    const Homogeneous hk = complete_homogeneous<P>(p, zk, gradient);
    S += cp * hk.h;
    if (!gradient) continue;
    hessian_weight[k] = p * (p - 1) * cp2 * hk.h2 * vol;
    for (int j = 0; j < 3; ++j) dz[j][k] = cp * hk.d[j];
  }
  CellIntegrals& out = sums.out;
  out.energy += vol * S;
  out.volume += vol;
  out.mass += vol * jet.value.rho;
  out.moment += (vol * jet.value.rho) * (t[0] + 0.25 * (w[0] + w[1] + w[2]));
  add_tet_moments(w, vol, second, sums);
  terms.sum_f = S;
  if (!gradient) return;
  for (int k = 0; k < 3; ++k) out.hessian.noalias() += hessian_weight[k] * (M.row(k).transpose() * M.row(k));  // eq. (6)
  Vec3 q;
  for (int m = 0; m < 3; ++m) q[m] = dz[0].dot(jet.dM[m] * w[0]) + dz[1].dot(jet.dM[m] * w[1]) + dz[2].dot(jet.dM[m] * w[2]);
  const double kappa = (p + 3.0) / (p + 4.0);
  terms.dfdy[0] = (1 - kappa) * q;
  for (int j = 0; j < 3; ++j) {
    const Vec3 dS = M.transpose() * dz[j];
    terms.dfdy[j + 1] = dS + (kappa / 3) * q;
    terms.dfdy[0] -= dS;
  }
}

}  // namespace

void sampled_tet(const FieldJet& jet, int p, const Vec3 t[4], double vol, bool gradient, bool second, CellSums& sums,
                 cell_motion::TetTerms& terms) {
  with_power(p, [&](auto P) { sampled_tet<decltype(P)::value>(jet, p, t, vol, gradient, second, sums, terms); });
}

// Where sampled_tet samples the field.
Vec3 sample_point(const Vec3 t[4], int p) {
  const double kappa = (p + 3.0) / (p + 4.0);
  return t[0] + (kappa / 3) * ((t[1] - t[0]) + (t[2] - t[0]) + (t[3] - t[0]));
}

}  // namespace cvtmesh::fan_tetrahedron
