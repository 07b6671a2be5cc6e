// One tetrahedron T = (x_i, t_1, t_2, t_3) of a cell's fan under the Lp
// energy (energy.hpp): its share of the cell's integrals, and what it gives
// the chain rule (cell_motion::TetTerms), by cubature at the rule's points or
// with the field sampled once on T and T integrated in closed form; and the
// closed-form pieces that the uniform field's fan shares.
#pragma once
#include <type_traits>
#include <vector>

#include "cell_motion.hpp"
#include "cvtmesh/engine/cell_energy.hpp"
#include "cvtmesh/engine/cubature.hpp"
#include "cvtmesh/engine/field.hpp"

namespace cvtmesh::fan_tetrahedron {

// A cell's running sums: its integrals and the moments about the seed.
struct CellSums {
  CellIntegrals out;
  Vec3 first_moment = Vec3::Zero();   // int (y - x_i)
  Mat3 second_moment = Mat3::Zero();  // int (y - x_i)(y - x_i)^T
};

// f(P) with P an std::integral_constant: p itself for the cases' powers 2,
// 4, 6 and 8 (the loops over n unroll), 0 (p read at run time) for any other.
template <class F>
void with_power(int p, F&& f) {
  switch (p) {
    case 2: return f(std::integral_constant<int, 2>{});
    case 4: return f(std::integral_constant<int, 4>{});
    case 6: return f(std::integral_constant<int, 6>{});
    case 8: return f(std::integral_constant<int, 8>{});
    default: return f(std::integral_constant<int, 0>{});
  }
}

// For one component l_k of M (y - x_i) on a fan tetrahedron (x_i, t_1, t_2, t_3),
// with z_j = l_k(t_j): h_p(z), h_(p-2)(z) and dh_p/dz_j = sum_t z_j^t h_(p-1-t)(z),
// h_n the complete homogeneous symmetric polynomial (int_T l_k^n = |T| C_n h_n(z)).
struct Homogeneous {
  double h = 0, h2 = 0;  // h_p, h_(p-2)
  double d[3] = {0, 0, 0};
};

template <int P>
Homogeneous complete_homogeneous(int p_given, const double z[3], bool derivatives) {
  const int p = P > 0 ? P : p_given;
  double h[33];  // h_0..h_p, p <= 32
  h[0] = 1;
  for (int n = 1; n <= p; ++n) h[n] = 0;
  for (int j = 0; j < 3; ++j)
    for (int n = 1; n <= p; ++n) h[n] += z[j] * h[n - 1];
  Homogeneous out;
  out.h = h[p];
  if (!derivatives) return out;
  out.h2 = h[p - 2];
  for (int j = 0; j < 3; ++j) {
    double d = 0, zt = 1;
    for (int n = 0; n < p; ++n, zt *= z[j]) d += zt * h[p - 1 - n];
    out.d[j] = d;
  }
  return out;
}

// A fan tetrahedron's share of a cell's moments about x_i (w_j = t_j - x_i).
inline void add_tet_moments(const Vec3 w[3], double vol, bool second, CellSums& sums) {
  const Vec3 sum_w = w[0] + w[1] + w[2];
  sums.first_moment += (0.25 * vol) * sum_w;
  if (!second) return;
  Mat3 outer = sum_w * sum_w.transpose();
  outer.noalias() += w[0] * w[0].transpose() + w[1] * w[1].transpose() + w[2] * w[2].transpose();
  sums.second_moment += (vol / 20) * outer;
}

// A varying field: the rule's points, with the field's derivative for df/dy.
void cubature_tet(const Field& field, const SimplexRule& rule, int p, const Vec3& xi, const Vec3 t[4], double vol,
                  bool gradient, bool second, CellSums& sums, cell_motion::TetTerms& terms);

// An isotropic field, M = rho^(1/p) I: rho(y) sum_k (y - x_i)_k^p by the rule.
void cubature_tet_isotropic(const Field& field, const SimplexRule& rule, int p, const Vec3& xi, const Vec3 t[4],
                            double vol, bool gradient, bool second, CellSums& sums, cell_motion::TetTerms& terms);

// The field sampled once, jet = the field at sample_point(t, p), T in closed form.
void sampled_tet(const FieldJet& jet, int p, const Vec3 t[4], double vol, bool gradient, bool second, CellSums& sums,
                 cell_motion::TetTerms& terms);

// The frame sampled once, frame = Field::anisotropy_jets at sample_point(t, p),
// and the density at the rule's points.
void frame_sampled_tet(const Field& field, const FieldJet& frame, const SimplexRule& rule, int p, const Vec3& xi,
                       const Vec3 t[4], double vol, bool gradient, bool second, CellSums& sums,
                       cell_motion::TetTerms& terms);

// Where sampled_tet and frame_sampled_tet sample the field.
Vec3 sample_point(const Vec3 t[4], int p);

}  // namespace cvtmesh::fan_tetrahedron
