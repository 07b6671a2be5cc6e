#include "cvtmesh/engine/energy.hpp"
#include "cvtmesh/engine/error.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "cell_motion.hpp"
#include "fan_tetrahedron.hpp"
#include "cvtmesh/engine/metric_lloyd.hpp"
#include "cvtmesh/engine/vertex_faces.hpp"

namespace cvtmesh {

namespace {

using namespace fan_tetrahedron;

// The foot a of x_i on a face's plane, and how dE/da reaches the seeds: on a
// bisector a = (x_i + x_k) / 2 (da/dx_i = da/dx_k = I / 2); on a fixed plane
// the projection of x_i (da/dx_i = I - n n^T / |n|^2).
Vec3 foot(const ConvexCell& piece, int face, const std::vector<Vec3>& seeds, int i) {
  const Plane& plane = piece.face_plane(face);
  const PlaneTag tag = piece.face_tag(face);
  const Vec3& xi = seeds[i];
  if (tag.kind() == PlaneKind::Bisector) return 0.5 * (xi + seeds[tag.id()]);
  return plane.foot(xi);
}

void add_foot_terms(const ConvexCell& piece, int face, const Vec3& dEda, NeighbourList neighbours,
                    Vec3& own, Vec3* cross) {
  const PlaneTag tag = piece.face_tag(face);
  if (tag.kind() != PlaneKind::Bisector) {
    own += cell_motion::fixed_foot_term(piece.face_plane(face), dEda);
    return;
  }
  own += 0.5 * dEda;
  const int slot = neighbours.slot(static_cast<int>(tag.id()));
  if (cross && slot >= 0) cross[slot] += 0.5 * dEda;
}

// How a Voronoi bisector moves: phi(y) = (x_k - x_i) . y - (|x_k|^2 - |x_i|^2) / 2
// (bisector()), so dphi/dx_i = x_i - y and dphi/dx_k = y - x_k.
void add_vertex_terms(const ConvexCell& piece, const VertexFaces& faces, const cell_motion::CornerShares& shares, int i,
                      const std::vector<Vec3>& seeds, const std::vector<Vec3>& dEdv, NeighbourList neighbours,
                      Vec3& own, Vec3* cross) {
  cell_motion::add_vertex_terms(piece, faces, shares, dEdv, neighbours, own, cross,
                                [&](int face, const Vec3& y, Vec3& dphi_i, Vec3& dphi_k) {
                                  dphi_i = seeds[i] - y;
                                  dphi_k = y - seeds[piece.face_tag(face).id()];
                                });
}

// The tetrahedra (x_i, v_0, v_k, v_(k+1)) of each face's fan from x_i. A
// uniform field is integrated exactly, so any decomposition gives the same
// E_i, continuous in the seeds; this one has the fewest tetrahedra.
// tet(face, v): v the piece's vertices t_1..t_3 of the tetrahedron (t_0 = x_i).
template <class Tet>
void for_each_fan_tet(const ConvexCell& piece, Tet&& tet) {
  for (int face = 0; face < piece.face_count(); ++face) {
    const int* loop = piece.face_begin(face);
    for (int k = 1; k + 1 < piece.face_size(face); ++k) {
      const int v[3] = {loop[0], loop[k], loop[k + 1]};
      tet(face, v);
    }
  }
}

// A piece on which M is uniform, integrated in closed form over the fan from
// x_i. On T = (x_i, t_1, t_2, t_3) every component l_k(y) = (M (y - x_i))_k is
// linear and vanishes at the apex, so with z_j = l_k(t_j):
//   int_T l_k^n = |T| C_n h_n(z_1, z_2, z_3),  C_n = n! 3! / (n + 3)!,
// h_n the complete homogeneous symmetric polynomial, and
//   dh_n/dz_j = sum_t z_j^t h_(n-1-t)(z).
// The derivatives are gathered by vertex in M's frame (dE/dz) and carried to
// space once per vertex: dEdv[v] = M^T dE/dz_v + (the volume's share). With M
// uniform, moving x_i with every vertex leaves E unchanged, so the explicit
// dE/dx_i is minus the sum of the dEdv. Adds the Hessian block of eq. (6).
// P > 0 fixes p at compile time (the loops over n unroll), P = 0 reads p.
// shares (with the gradient) gets each face's share at degenerate vertices.
template <int P>
void uniform_piece(const ConvexCell& piece, const FieldSample& field, int p_given, const Vec3& xi, bool gradient,
                   bool second, CellSums& sums, std::vector<Vec3>& dEdv, cell_motion::CornerShares* shares) {
  const int p = P > 0 ? P : p_given;
  const Mat3& M = field.M;
  const double cp = 6.0 / ((p + 1.0) * (p + 2.0) * (p + 3.0));
  const double cp2 = 6.0 / ((p - 1.0) * p * (p + 1.0));
  thread_local std::vector<Vec3> w, z, dz;  // by vertex: v - x_i, M (v - x_i), dE/dz
  const int nv = piece.vertex_count();
  w.resize(nv);
  z.resize(nv);
  for (int v = 0; v < nv; ++v) {
    w[v] = piece.vertex(v) - xi;
    z[v] = M * w[v];
  }
  if (gradient) {
    dz.assign(nv, Vec3::Zero());
    dEdv.assign(nv, Vec3::Zero());
  }
  CellIntegrals& out = sums.out;
  Vec3 hessian_weight = Vec3::Zero();  // by component k: int p (p - 1) C l_k^(p-2)
  for_each_fan_tet(piece, [&](int face, const int t[3]) {
    const Vec3 &wa = w[t[0]], &wb = w[t[1]], &wc = w[t[2]];
    const Vec3 dvol_a = wb.cross(wc) / 6;  // d|T|/dt_1, as |T| = t_1 . (t_2 x t_3) / 6
    const double vol = wa.dot(dvol_a);
    double sum_f = 0;
    Vec3 dh[3];
    for (int k = 0; k < 3; ++k) {
      const double zk[3] = {z[t[0]][k], z[t[1]][k], z[t[2]][k]};
      const Homogeneous hk = complete_homogeneous<P>(p, zk, gradient);
      sum_f += cp * hk.h;
      if (!gradient) continue;
      hessian_weight[k] += p * (p - 1) * cp2 * hk.h2 * vol;
      for (int j = 0; j < 3; ++j) dh[j][k] = cp * hk.d[j];
    }
    const Vec3 tet_w[3] = {wa, wb, wc};
    out.energy += vol * sum_f;
    out.volume += vol;
    out.mass += vol * field.rho;
    out.moment += (vol * field.rho) * (xi + 0.25 * (wa + wb + wc));
    add_tet_moments(tet_w, vol, second, sums);
    if (!gradient) return;
    const Vec3 dvol[3] = {dvol_a, wc.cross(wa) / 6, wa.cross(wb) / 6};
    for (int j = 0; j < 3; ++j) {
      dz[t[j]] += vol * dh[j];
      dEdv[t[j]] += sum_f * dvol[j];
      if (shares->degenerate(t[j])) shares->add(face, t[j], M.transpose() * (vol * dh[j]) + sum_f * dvol[j]);
    }
  });
  if (!gradient) return;
  for (int k = 0; k < 3; ++k) out.hessian.noalias() += hessian_weight[k] * (M.row(k).transpose() * M.row(k));
  for (int v = 0; v < nv; ++v) {
    dEdv[v].noalias() += M.transpose() * dz[v];
    out.gradient -= dEdv[v];
  }
}

void uniform_piece(const ConvexCell& piece, const FieldSample& field, int p, const Vec3& xi, bool gradient,
                   bool second, CellSums& sums, std::vector<Vec3>& dEdv, cell_motion::CornerShares* shares) {
  with_power(p, [&](auto P) {
    uniform_piece<decltype(P)::value>(piece, field, p, xi, gradient, second, sums, dEdv, shares);
  });
}

// The cell's centroid, and its covariance with Moments::Second, from the moments about x_i.
CellIntegrals finish(CellSums& sums, const Vec3& xi, bool second) {
  CellIntegrals& out = sums.out;
  if (out.volume > 0) {
    const Vec3 m = sums.first_moment / out.volume;
    out.centroid = xi + m;
    if (second) out.covariance = sums.second_moment / out.volume - m * m.transpose();
  }
  return out;
}

// Each piece k with M constant on it (sample_of(k)): the fan from x_i,
// integrated in closed form, and the vertex terms of its derivatives.
template <class SampleOf>
void add_uniform_pieces(CellSums& sums, int i, const std::vector<Vec3>& seeds, const std::vector<ConvexCell>& pieces,
                        SampleOf&& sample_of, int p, bool gradient, bool second, NeighbourList neighbours,
                        Vec3* cross) {
  thread_local std::vector<Vec3> dEdv;  // dE_i / dv by vertex of the piece
  thread_local VertexFaces faces;
  thread_local cell_motion::CornerShares shares;
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const ConvexCell& piece = pieces[k];
    if (gradient) {
      faces.build(piece);
      shares.reset(faces, piece.vertex_count());
    }
    uniform_piece(piece, sample_of(k), p, seeds[i], gradient, second, sums, dEdv, &shares);
    if (gradient) add_vertex_terms(piece, faces, shares, i, seeds, dEdv, neighbours, sums.out.gradient, cross);
  }
}

}  // namespace

LpEnergy::LpEnergy(const Field& field, int p, int margin, Derivatives derivatives, Moments moments)
    : field_(field),
      p_(p),
      derivatives_(derivatives),
      moments_(moments),
      volume_rule_(grundmann_moeller(3, p + margin)),
      per_tetrahedron_(field.varies() && field.resolved_sampling() == FieldSampling::Tetrahedron),
      frame_per_tetrahedron_(field.varies() && field.resolved_sampling() == FieldSampling::Frame) {
  if (p < 2 || p % 2) throw InputError("the power p must be even and >= 2");
  if (!field.varies() && p == 2) {
    const Mat3 M = field.sample(Vec3::Zero(), p).M;
    const Mat3 S = M.transpose() * M;
    const double s = S.trace() / 3;
    if ((S - s * Mat3::Identity()).norm() <= 1e-14 * s) isotropic_scale_ = s;
  }
}

CellIntegrals LpEnergy::integrate(int i, const std::vector<Vec3>& seeds, const std::vector<ConvexCell>& pieces,
                                  NeighbourList neighbours, Vec3* cross) const {
  const bool gradient = derivatives_ != Derivatives::None;
  const bool second = moments_ == Moments::Second;
  if (cross) std::fill(cross, cross + neighbours.count(), Vec3::Zero());
  const Vec3& xi = seeds[i];
  const bool uniform = !field_.varies();
  const FieldSample at_seed = uniform ? field_.sample(xi, p_) : FieldSample{};
  CellSums sums;
  if (derivatives_ == Derivatives::Total && isotropic_scale_ > 0) {
    // f = s |y - x_i|^2 is continuous across bisectors, so the facet terms of
    // Proposition 1 cancel in the sum: dE/dx_i = 2 s int (x_i - y), eq. (3).
    thread_local std::vector<Vec3> unused;
    for (const ConvexCell& piece : pieces) uniform_piece(piece, at_seed, p_, xi, false, second, sums, unused, nullptr);
    sums.out.gradient = -2 * isotropic_scale_ * sums.first_moment;
    sums.out.hessian = 2 * isotropic_scale_ * sums.out.volume * Mat3::Identity();  // eq. (6)
    return finish(sums, xi, second);
  }
  if (uniform) {
    add_uniform_pieces(sums, i, seeds, pieces, [&](std::size_t) -> const FieldSample& { return at_seed; }, p_,
                       gradient, second, neighbours, cross);
    return finish(sums, xi, second);
  }
  const bool isotropic = field_.isotropic();
  thread_local std::vector<Vec3> dEdv;  // dE_i^h / dv by vertex of the piece
  thread_local VertexFaces faces;
  thread_local cell_motion::CornerShares shares;
  thread_local std::vector<Vec3> at;      // per tetrahedron: each fan tetrahedron's sample point
  thread_local std::vector<FieldJet> jet;  // and the field there
  for (const ConvexCell& piece : pieces) {
    if (gradient) {
      dEdv.assign(piece.vertex_count(), Vec3::Zero());
      faces.build(piece);
      shares.reset(faces, piece.vertex_count());
    }
    Vec3 own = Vec3::Zero();  // the apex's and the feet's share of dE_i/dx_i
    if (per_tetrahedron_ || frame_per_tetrahedron_) {  // the piece's sample points first, for the field's batches
      at.clear();
      for (int face = 0; face < piece.face_count(); ++face) {
        const int* loop = piece.face_begin(face);
        const int n = piece.face_size(face);
        const Vec3 a = foot(piece, face, seeds, i);
        for (int k = 0; k < n; ++k) {
          const Vec3 t[4] = {xi, a, piece.vertex(loop[k]), piece.vertex(loop[k + 1 == n ? 0 : k + 1])};
          at.push_back(sample_point(t, p_));
        }
      }
      jet.resize(at.size());
      if (frame_per_tetrahedron_) field_.anisotropy_jets(at.data(), at.size(), p_, jet.data());
      else if (gradient) field_.jets(at.data(), at.size(), p_, jet.data());
      else
        for (std::size_t k = 0; k < at.size(); ++k) jet[k].value = field_.sample(at[k], p_);
    }
    std::size_t tet_index = 0;
    // Tets (c, a, b, d): c = x_i, a the foot of x_i on a face's plane, (b, d)
    // each edge of that face. Apex and feet move continuously with the seeds,
    // so the cubature's E^h changes continuously when the cell's
    // combinatorics does (a fan from one of the cell's vertices would jump).
    for (int face = 0; face < piece.face_count(); ++face) {
      const int* loop = piece.face_begin(face);
      const int n = piece.face_size(face);
      const Vec3 a = foot(piece, face, seeds, i);
      Vec3 dEda = Vec3::Zero();
      for (int k = 0; k < n; ++k) {
        const int ib = loop[k], id = loop[k + 1 == n ? 0 : k + 1];
        const Vec3 t[4] = {xi, a, piece.vertex(ib), piece.vertex(id)};
        const double vol = tet_volume(t[0], t[1], t[2], t[3]);
        cell_motion::TetTerms terms;
        if (per_tetrahedron_) sampled_tet(jet[tet_index++], p_, t, vol, gradient, second, sums, terms);
        else if (frame_per_tetrahedron_)
          frame_sampled_tet(field_, jet[tet_index++], volume_rule_, p_, xi, t, vol, gradient, second, sums, terms);
        else if (isotropic) cubature_tet_isotropic(field_, volume_rule_, p_, xi, t, vol, gradient, second, sums, terms);
        else cubature_tet(field_, volume_rule_, p_, xi, t, vol, gradient, second, sums, terms);
        if (gradient) cell_motion::add_tet_terms(t, vol, terms, face, own, dEda, ib, id, dEdv, shares);
      }
      if (gradient) add_foot_terms(piece, face, dEda, neighbours, own, cross);
    }
    if (!gradient) continue;
    add_vertex_terms(piece, faces, shares, i, seeds, dEdv, neighbours, sums.out.gradient, cross);
    sums.out.gradient += own;
  }
  return finish(sums, xi, second);
}

CellIntegrals integrate_piecewise_uniform(int i, const std::vector<Vec3>& seeds, const std::vector<ConvexCell>& pieces,
                                          const FieldSample* sample, int p, Derivatives derivatives, Moments moments,
                                          NeighbourList neighbours, Vec3* cross) {
  const bool gradient = derivatives != Derivatives::None;
  const bool second = moments == Moments::Second;
  if (cross) std::fill(cross, cross + neighbours.count(), Vec3::Zero());
  CellSums sums;
  add_uniform_pieces(sums, i, seeds, pieces, [&](std::size_t k) -> const FieldSample& { return sample[k]; }, p,
                     gradient, second, neighbours, cross);
  return finish(sums, seeds[i], second);
}

LpModel::LpModel(const Field& field, int margin)
    : field_(field),
      density_(field.varies() ? field.density_field("density") : Field::uniform("density", Mat3::Identity())),
      margin_(margin) {
  if (margin < 0 || margin > 8) throw InputError("the cubature margin must be in 0..8");
}

std::unique_ptr<CellEnergy> LpModel::make(int p, Derivatives derivatives, Moments moments) const {
  return std::make_unique<LpEnergy>(field_, p, margin_, derivatives, moments);
}

std::unique_ptr<CellEnergy> LpModel::lloyd() const {
  return std::make_unique<LpEnergy>(density_, 2, margin_, Derivatives::None);
}

std::optional<Mat3> LpModel::lloyd_metric(const Region&) const { return uniform_metric(field_); }

}  // namespace cvtmesh
