#include "cvtmesh/engine/energy.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cvtmesh {

namespace {

// Componentwise r^n for even n >= 0.
Eigen::Array3d even_power(const Eigen::Array3d& r, int n) {
  const Eigen::Array3d sq = r * r;
  Eigen::Array3d out = Eigen::Array3d::Ones();
  for (int k = 0; k < n; k += 2) out *= sq;
  return out;
}

// ||r||_p^p for even p.
double lp_power(const Vec3& r, int p) { return even_power(r.array(), p).sum(); }

// Calls f(y, w) at every cubature point of `piece`, fanned from its vertex 0
// into tets (c, a, v_k, v_k+1): faces through vertex 0 add nothing.
template <class F>
void over_cell(const ConvexCell& piece, const SimplexRule& rule, F&& f) {
  const Vec3 c = piece.vertex(0);
  for (int face = 0; face < piece.face_count(); ++face) {
    const int* loop = piece.face_begin(face);
    const int n = piece.face_size(face);
    if (std::find(loop, loop + n, 0) != loop + n) continue;
    const Vec3& a = piece.vertex(loop[0]);
    for (int k = 1; k + 1 < n; ++k) {
      const Vec3& b = piece.vertex(loop[k]);
      const Vec3& d = piece.vertex(loop[k + 1]);
      const double vol = tet_volume(c, a, b, d);
      if (vol == 0) continue;
      for (std::size_t pt = 0; pt < rule.weight.size(); ++pt) {
        const auto& l = rule.barycentric[pt];
        f(Vec3(l[0] * c + l[1] * a + l[2] * b + l[3] * d), vol * rule.weight[pt]);
      }
    }
  }
}

}  // namespace

LpEnergy::LpEnergy(const Field& field, int p, int margin, FacetTerms facet_terms)
    : field_(field), p_(p), facet_terms_(facet_terms), volume_rule_(grundmann_moeller(3, p + margin)),
      facet_rule_(grundmann_moeller(2, p + margin)) {
  if (p < 2 || p % 2) throw std::invalid_argument("the power p must be even and >= 2");
  if (facet_terms == FacetTerms::Cancel && p != 2) throw std::invalid_argument("facet terms cancel only for p = 2");
}

CellIntegrals LpEnergy::integrate(int i, const std::vector<Vec3>& seeds, const std::vector<ConvexCell>& pieces,
                                  std::vector<FacetTerm>* facets) const {
  CellIntegrals out;
  if (facets) facets->clear();
  const Vec3& xi = seeds[i];
  const int p = p_;
  Vec3 first_moment = Vec3::Zero();
  Mat3 second_moment = Mat3::Zero();  // int (y - xi)(y - xi)^T
  for (const ConvexCell& piece : pieces) {
    over_cell(piece, volume_rule_, [&](const Vec3& y, double w) {
      const FieldSample s = field_.sample(y, p);
      const Vec3 dy = y - xi;
      const Eigen::Array3d r = (s.M * dy).array();
      const Eigen::Array3d r2 = even_power(r, p - 2);  // componentwise r^(p-2)
      const Eigen::Array3d r1 = r2 * r;  // r^(p-1)
      out.energy += w * (r1 * r).sum();
      out.gradient.noalias() -= s.M.transpose() * (r1 * (w * p)).matrix();  // (*) of Prop. 1
      const Mat3 DM = (r2 * (w * p * (p - 1))).matrix().asDiagonal() * s.M;
      out.hessian.noalias() += s.M.transpose() * DM;  // eq. (6)
      out.volume += w;
      out.mass += w * s.rho;
      out.moment += (w * s.rho) * y;
      first_moment += w * dy;
      second_moment.noalias() += (w * dy) * dy.transpose();
    });
    // Facet terms of Proposition 1, on bisector faces only.
    for (int f = 0; facet_terms_ == FacetTerms::Integrate && f < piece.face_count(); ++f) {
      const PlaneTag tag = piece.face_tag(f);
      if (tag.kind() != PlaneKind::Bisector) continue;
      const int* loop = piece.face_begin(f);
      const int n = piece.face_size(f);
      const Vec3& a = piece.vertex(loop[0]);
      const Vec3& xk = seeds[tag.id()];
      const double inv_dist = 1.0 / (xk - xi).norm();
      Vec3 own = Vec3::Zero(), other = Vec3::Zero();
      for (int k = 1; k + 1 < n; ++k) {
        const Vec3& b = piece.vertex(loop[k]);
        const Vec3& d = piece.vertex(loop[k + 1]);
        const double area = 0.5 * (b - a).cross(d - a).norm();
        if (area == 0) continue;
        for (std::size_t pt = 0; pt < facet_rule_.weight.size(); ++pt) {
          const auto& l = facet_rule_.barycentric[pt];
          const Vec3 z = l[0] * a + l[1] * b + l[2] * d;
          const Mat3 M = field_.sample(z, p).M;
          const Vec3 v = (area * facet_rule_.weight[pt] * inv_dist) * (z - xi);
          own += lp_power(M * (z - xi), p) * v;
          other += lp_power(M * (z - xk), p) * v;
        }
      }
      out.gradient += own - other;
      if (facets) {
        const int nb = static_cast<int>(tag.id());
        auto it = std::find_if(facets->begin(), facets->end(), [nb](const FacetTerm& t) { return t.neighbour == nb; });
        if (it == facets->end()) facets->push_back({nb, own, other});
        else it->own += own, it->other += other;
      }
    }
  }
  if (out.volume > 0) {
    const Vec3 m = first_moment / out.volume;
    out.centroid = xi + m;
    out.covariance = second_moment / out.volume - m * m.transpose();
  }
  return out;
}

double LpEnergy::energy(int i, const std::vector<Vec3>& seeds, const std::vector<ConvexCell>& pieces) const {
  double e = 0;
  const Vec3& xi = seeds[i];
  for (const ConvexCell& piece : pieces)
    over_cell(piece, volume_rule_, [&](const Vec3& y, double w) {
      const Eigen::Array3d r = (field_.sample(y, p_).M * (y - xi)).array();
      e += w * ((even_power(r, p_ - 2) * r) * r).sum();  // as in integrate, to the bit
    });
  return e;
}

}  // namespace cvtmesh
