#include "cvtmesh/engine/ovt.hpp"

#include <Eigen/LU>
#include <cmath>

#include "cell_motion.hpp"
#include "cvtmesh/engine/cubature.hpp"
#include "cvtmesh/engine/error.hpp"
#include "cvtmesh/engine/parallel.hpp"
#include "cvtmesh/engine/vertex_faces.hpp"

namespace cvtmesh {

PowerSites ovt_sites(const ConvexFunction& f, const std::vector<Vec3>& seeds) {
  PowerSites s;
  s.point.resize(seeds.size());
  s.weight.resize(seeds.size());
  parallel_for(seeds.size(), [&](std::size_t i) {
    const Vec3& x = seeds[i];
    const Vec3 g = f.gradient(x);
    s.point[i] = 0.5 * g;                                     // eq. (13)
    s.weight[i] = 0.25 * g.squaredNorm() + f.value(x) - g.dot(x);
  });
  return s;
}

namespace {

// det Hess f, with a floor where it is singular (g3 on z = 0), so that the
// densities built from it stay positive and finite.
double floored_determinant(const Mat3& H) {
  const double t = std::max(H.trace() / 3, 1e-300);
  return std::max(H.determinant(), 1e-12 * t * t * t);
}

// How the power bisector of x_i against x_k moves: phi(y) = (T_k(y) - T_i(y)) / 2
// (power_bisector() of ovt_sites()), and dT_i(y)/dx_i = Hess f(x_i) (y - x_i),
// so dphi/dx_i = -H_i (y - x_i) / 2 and dphi/dx_k = H_k (y - x_k) / 2.
// With f = |y|^2 (H = 2 I) these are the Voronoi bisector's.
struct PowerFace {
  const Plane* plane = nullptr;
  int k = -1;  // the other seed, -1 on a fixed plane
  Mat3 Hk;     // Hess f(x_k)
};

// The foot a = x_i - s n of x_i on a power bisector, s = phi(x_i) / |n|^2,
// n = (grad f(x_k) - grad f(x_i)) / 2, and dE/da carried to x_i and x_k:
//   ds/dx_i = (n + s H_i n) / |n|^2,  ds/dx_k = (H_k (x_i - x_k) / 2 - s H_k n) / |n|^2,
//   da/dx_i = I - n ds/dx_i^T + s H_i / 2,  da/dx_k = -n ds/dx_k^T - s H_k / 2.
void add_power_foot_terms(const PowerFace& face, const Vec3& xi, const Vec3& xk, const Mat3& Hi, const Vec3& dEda,
                          Vec3& own, Vec3* cross_k) {
  const Vec3& n = face.plane->n;
  const double nn = n.squaredNorm(), s = face.plane->eval(xi) / nn, ndE = n.dot(dEda);
  const Vec3 ds_i = (n + s * (Hi * n)) / nn;
  const Vec3 ds_k = (0.5 * (face.Hk * (xi - xk)) - s * (face.Hk * n)) / nn;
  own += dEda - ndE * ds_i + (0.5 * s) * (Hi * dEda);
  if (cross_k) *cross_k -= ndE * ds_k + (0.5 * s) * (face.Hk * dEda);
}

constexpr int kRuleDegree = 5;

// Whether the rule integrates rho (f - T_i) exactly: rho = 1 and f a polynomial of degree up to the rule's.
bool exact_rule(const OvtModel& model) {
  const int degree = model.function().polynomial_degree();
  return !model.modulated() && degree > 0 && degree <= kRuleDegree;
}

class OvtEnergy : public CellEnergy {
 public:
  OvtEnergy(const OvtModel& model, Derivatives derivatives, Moments moments)
      : model_(model),
        derivatives_(derivatives),
        moments_(moments),
        rule_(grundmann_moeller(3, kRuleDegree)),
        points_move_(derivatives != Derivatives::None && !exact_rule(model)) {}

  std::optional<PowerSites> power_sites(const std::vector<Vec3>& seeds) const override {
    return model_.power_sites(seeds);
  }

  // The cubature energy and its exact derivative: eq. (16)'s term, where the
  // integrand depends on x_i through T_i, and the chain rule through the
  // cubature points, which move with the fan's apex, feet and vertices
  // (cell_motion.hpp). For the exact integral the latter cancel between
  // neighbours (the integrand is continuous across the cells' faces); for the
  // cubature they do not where rho (f - T_i) is not a polynomial of degree
  // up to the rule's, and a gradient that leaves them out is off by the
  // rule's error. Where it is one, they are left out.
  CellIntegrals integrate(int i, const std::vector<Vec3>& seeds, const std::vector<ConvexCell>& pieces,
                          NeighbourList neighbours, Vec3* cross) const override {
    const ConvexFunction& f = model_.function();
    const bool gradient = derivatives_ != Derivatives::None, motion = points_move_;
    const Vec3& xi = seeds[i];
    CellIntegrals out;
    if (cross) std::fill(cross, cross + neighbours.count(), Vec3::Zero());
    if (pieces.empty()) return out;
    const double fi = f.value(xi);
    const Vec3 gi = f.gradient(xi);
    const Mat3 Hi = gradient ? f.hessian(xi) : Mat3::Zero();
    Vec3 first = Vec3::Zero();   // int (y - x_i)
    Mat3 second = Mat3::Zero();  // int (y - x_i)(y - x_i)^T
    Vec3 own = Vec3::Zero();     // dE_i/dx_i through the moving points
    thread_local std::vector<PowerFace> faces;
    thread_local std::vector<Vec3> dEdv;
    thread_local VertexFaces vertex_faces;
    thread_local cell_motion::CornerShares shares;
    for (const ConvexCell& piece : pieces) {
      if (motion) {
        dEdv.assign(piece.vertex_count(), Vec3::Zero());
        vertex_faces.build(piece);
        shares.reset(vertex_faces, piece.vertex_count());
        faces.resize(piece.face_count());
        for (int face = 0; face < piece.face_count(); ++face) {
          PowerFace& pf = faces[face];
          pf.plane = &piece.face_plane(face);
          const PlaneTag tag = piece.face_tag(face);
          pf.k = tag.kind() == PlaneKind::Bisector ? static_cast<int>(tag.id()) : -1;
          if (pf.k >= 0) pf.Hk = f.hessian(seeds[pf.k]);
        }
      }
      // Tets (x_i, a, b, d): a the foot of x_i on a face's plane, (b, d) each
      // edge of that face, with signed volumes where x_i lies outside the
      // piece. Apex and feet move continuously with the seeds, so the
      // cubature energy of a varying density does not jump when the cell's
      // combinatorics changes (a fan from one of the piece's own points would).
      for (int face = 0; face < piece.face_count(); ++face) {
        const int* loop = piece.face_begin(face);
        const int n = piece.face_size(face);
        const Vec3 foot = piece.face_plane(face).foot(xi);
        Vec3 dEda = Vec3::Zero();
        for (int k = 0; k < n; ++k) {
          const int ib = loop[k], id = loop[k + 1 == n ? 0 : k + 1];
          const Vec3 t[4] = {xi, foot, piece.vertex(ib), piece.vertex(id)};
          const double vol = tet_volume(t[0], t[1], t[2], t[3]);
          cell_motion::TetTerms terms;
          for (std::size_t q = 0; q < rule_.weight.size(); ++q) {
            const auto& l = rule_.barycentric[q];
            const Vec3 y = l[0] * t[0] + l[1] * t[1] + l[2] * t[2] + l[3] * t[3];
            const Vec3 d = y - xi;
            const double w = rule_.weight[q] * vol, rho = model_.density(y);
            const double phi = f.value(y) - fi - gi.dot(d), wr = w * rho;
            out.energy += wr * phi;  // eq. (22)
            out.volume += w;
            out.mass += wr;
            out.moment += wr * y;
            first += w * d;
            if (moments_ == Moments::Second) second += w * d * d.transpose();
            if (!motion) continue;
            const Vec3 dFdy = rho * (f.gradient(y) - gi) + phi * model_.density_gradient(y, rho);
            terms.sum_f += rule_.weight[q] * rho * phi;
            for (int j = 0; j < 4; ++j) terms.dfdy[j] += (rule_.weight[q] * l[j]) * dFdy;
          }
          if (motion) cell_motion::add_tet_terms(t, vol, terms, face, own, dEda, ib, id, dEdv, shares);
        }
        if (!motion) continue;
        const PowerFace& pf = faces[face];
        if (pf.k < 0) {
          own += cell_motion::fixed_foot_term(*pf.plane, dEda);
        } else {
          const int slot = neighbours.slot(pf.k);
          add_power_foot_terms(pf, xi, seeds[pf.k], Hi, dEda, own, cross && slot >= 0 ? cross + slot : nullptr);
        }
      }
      if (!motion) continue;
      cell_motion::add_vertex_terms(piece, vertex_faces, shares, dEdv, neighbours, own, cross,
                                    [&](int face, const Vec3& y, Vec3& dphi_i, Vec3& dphi_k) {
                                      dphi_i = -0.5 * (Hi * (y - xi));
                                      dphi_k = 0.5 * (faces[face].Hk * (y - seeds[faces[face].k]));
                                    });
    }
    if (out.volume > 0) {
      const Vec3 m = first / out.volume;
      out.centroid = xi + m;
      if (moments_ == Moments::Second) out.covariance = second / out.volume - m * m.transpose();
    }
    if (gradient) {
      out.gradient = Hi * (out.mass * xi - out.moment) + own;  // eq. (16) and the points' motion
      out.hessian = out.mass * Hi;
    }
    return out;
  }

 private:
  const OvtModel& model_;
  Derivatives derivatives_;
  Moments moments_;
  SimplexRule rule_;
  bool points_move_;
};

}  // namespace

OvtModel::OvtModel(const ConvexFunction& f, Field::Scalar rho) : f_(f), rho_(std::move(rho)) {}

Vec3 OvtModel::density_gradient(const Vec3& y, double rho) const {
  if (!rho_) return Vec3::Zero();
  // Forward differences from rho(y), which the caller has: a modulation is
  // given by its values (a sizing field, the hierarchy's falloff table). The
  // step keeps truncation and rounding near 1e-7 of rho / length.
  const double h = 1e-7 * f_.length_scale();
  Vec3 g;
  for (int a = 0; a < 3; ++a) {
    Vec3 up = y;
    up[a] += h;
    g[a] = (rho_(up) - rho) / h;
  }
  return g;
}

std::unique_ptr<CellEnergy> OvtModel::make(int p, Derivatives derivatives, Moments moments) const {
  if (p != 2) throw InputError("the ovt energy has no power p: p must be 2 (got " + std::to_string(p) + ")");
  return std::make_unique<OvtEnergy>(*this, derivatives, moments);
}

std::unique_ptr<CellEnergy> OvtModel::lloyd() const {
  return std::make_unique<OvtEnergy>(*this, Derivatives::None, Moments::First);
}

Field OvtModel::size_field() const {
  const ConvexFunction& f = f_;
  const Field::Scalar rho = rho_;
  Field field = Field::isotropic("ovt:" + f.name(), [&f, rho](const Vec3& y) {
    return (rho ? rho(y) : 1.0) * std::cbrt(floored_determinant(f.hessian(y)));
  });
  field.set_length_scale(f.length_scale());
  return field;
}

std::vector<std::array<int, 4>> ovt_dual_triangulation(const ConvexFunction& f, const std::vector<Vec3>& seeds,
                                                       const Region& region) {
  const PowerSites sites = ovt_sites(f, seeds);
  const std::vector<std::array<int, 4>> all = regular_triangulation(sites).tetrahedra;
  std::vector<char> keep(all.size(), 0);
  parallel_for(all.size(), [&](std::size_t t) {
    const auto& v = all[t];
    Mat3 A;
    Vec3 b;
    for (int k = 0; k < 3; ++k) {
      const Plane pl = power_bisector(sites, v[0], v[k + 1]);
      A.row(k) = pl.n.transpose();
      b[k] = pl.d;
    }
    const Vec3 y = A.partialPivLu().solve(b);  // the dual vertex: equal power to the four sites
    keep[t] = y.allFinite() && (region.is_box() ? region.box.contains(y) : region.domain->locate(y) >= 0);
  });
  std::vector<std::array<int, 4>> kept;
  for (std::size_t t = 0; t < all.size(); ++t)
    if (keep[t]) kept.push_back(all[t]);
  return kept;
}

Field::Scalar ovt_sizing_density(const ConvexFunction& f, Field::Scalar h) {
  return [&f, h = std::move(h)](const Vec3& y) {  // eq. (25), n = 3
    const double a = std::abs(h(y)), a2 = a * a;
    return 1.0 / (std::cbrt(floored_determinant(f.hessian(y))) * (a2 * a2 * a));
  };
}

}  // namespace cvtmesh
