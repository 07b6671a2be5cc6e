#include "cvtmesh/engine/ovt.hpp"

#include <Eigen/LU>
#include <cmath>

#include "cvtmesh/engine/cubature.hpp"
#include "cvtmesh/engine/error.hpp"
#include "cvtmesh/engine/parallel.hpp"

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
  return std::max(H.determinant(), 1e-12 * std::pow(std::max(H.trace() / 3, 1e-300), 3));
}

class OvtEnergy : public CellEnergy {
 public:
  OvtEnergy(const OvtModel& model, Derivatives derivatives, Moments moments)
      : model_(model), derivatives_(derivatives), moments_(moments), rule_(grundmann_moeller(3, 5)) {}

  std::optional<PowerSites> power_sites(const std::vector<Vec3>& seeds) const override {
    return model_.power_sites(seeds);
  }

  CellIntegrals integrate(int i, const std::vector<Vec3>& seeds, const std::vector<ConvexCell>& pieces,
                          const Neighbours& neighbours, Vec3* cross) const override {
    const ConvexFunction& f = model_.function();
    const Vec3& xi = seeds[i];
    CellIntegrals out;
    if (cross) std::fill(cross, cross + neighbours.count(i), Vec3::Zero());  // no facet terms (eq. 16)
    if (pieces.empty()) return out;
    const double fi = f.value(xi);
    const Vec3 gi = f.gradient(xi);
    Vec3 first = Vec3::Zero();  // int (y - x_i)
    Mat3 second = Mat3::Zero();  // int (y - x_i)(y - x_i)^T
    // Tets (x_i, a, b, d): a the foot of x_i on a face's plane, (b, d) each
    // edge of that face, with signed volumes where x_i lies outside the piece.
    // Apex and feet move continuously with the seeds, so the cubature energy
    // of a varying density does not jump when the cell's combinatorics changes
    // (a fan from one of the piece's own points would).
    for (const ConvexCell& piece : pieces) {
      for (int face = 0; face < piece.face_count(); ++face) {
        const int* loop = piece.face_begin(face);
        const int n = piece.face_size(face);
        const Vec3 foot = piece.face_plane(face).foot(xi);
        for (int k = 0; k < n; ++k) {
          const Vec3 t[4] = {xi, foot, piece.vertex(loop[k]), piece.vertex(loop[k + 1 == n ? 0 : k + 1])};
          const double vol = tet_volume(t[0], t[1], t[2], t[3]);
          for (std::size_t q = 0; q < rule_.weight.size(); ++q) {
            const auto& l = rule_.barycentric[q];
            const Vec3 y = l[0] * t[0] + l[1] * t[1] + l[2] * t[2] + l[3] * t[3];
            const Vec3 d = y - xi;
            const double w = rule_.weight[q] * vol, wr = w * model_.density(y);
            out.energy += wr * (f.value(y) - fi - gi.dot(d));  // eq. (22)
            out.volume += w;
            out.mass += wr;
            out.moment += wr * y;
            first += w * d;
            if (moments_ == Moments::Second) second += w * d * d.transpose();
          }
        }
      }
    }
    if (out.volume > 0) {
      const Vec3 m = first / out.volume;
      out.centroid = xi + m;
      if (moments_ == Moments::Second) out.covariance = second / out.volume - m * m.transpose();
    }
    if (derivatives_ != Derivatives::None) {
      const Mat3 H = f.hessian(xi);
      out.gradient = H * (out.mass * xi - out.moment);  // eq. (16)
      out.hessian = out.mass * H;
    }
    return out;
  }

 private:
  const OvtModel& model_;
  Derivatives derivatives_;
  Moments moments_;
  SimplexRule rule_;
};

}  // namespace

OvtModel::OvtModel(const ConvexFunction& f, Field::Scalar rho) : f_(f), rho_(std::move(rho)) {}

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
    return 1.0 / (std::cbrt(floored_determinant(f.hessian(y))) * std::pow(std::abs(h(y)), 5));
  };
}

}  // namespace cvtmesh
