// How a restricted cell's cubature moves with the seeds: the chain rule that
// carries the derivatives of a cell's integral with respect to its points
// (the fan's apex x_i, the feet on the faces' planes, the piece's vertices)
// to the seeds whose bisectors hold them. Shared by the energies that
// differentiate their cubature exactly (energy.cpp, ovt.cpp).
#pragma once
#include <algorithm>
#include <cmath>
#include <vector>

#include "cvtmesh/engine/convex_cell.hpp"
#include "cvtmesh/engine/delaunay.hpp"
#include "cvtmesh/engine/tolerances.hpp"
#include "cvtmesh/engine/vertex_faces.hpp"

namespace cvtmesh::cell_motion {

// The three faces whose planes define vertex v: the only three through it, or
// where more meet (a degenerate vertex) the three with the best-conditioned
// normals. Returns false if fewer than three faces meet there.
inline bool defining_faces(const ConvexCell& piece, const int* faces, int n, int out[3]) {
  if (n < 3) return false;
  out[0] = faces[0], out[1] = faces[1], out[2] = faces[2];
  if (n == 3) return true;
  double best = -1;
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b)
      for (int c = b + 1; c < n; ++c) {
        Mat3 A;
        A.row(0) = piece.face_plane(faces[a]).n.normalized();
        A.row(1) = piece.face_plane(faces[b]).n.normalized();
        A.row(2) = piece.face_plane(faces[c]).n.normalized();
        const double det = std::abs(A.determinant());
        if (det > best) best = det, out[0] = faces[a], out[1] = faces[b], out[2] = faces[c];
      }
  return true;
}

// Where more than three faces meet at a vertex (a degenerate vertex: seeds on
// a common sphere whose Voronoi vertices the clipping merged, or a Voronoi
// vertex on a wall), no three of their planes say how the vertex moves for
// every face. Perturbed, it splits into vertices of three planes each, and to
// first order each face's polygon moves its corner along its lines with the
// two faces next to it in its loop. So the share of dE/dv that each face's
// fan tetrahedra give such a vertex is kept apart, and carried through the
// corner's own three planes (add_vertex_terms).
class CornerShares {
 public:
  /// For a piece whose faces through each vertex are `faces`.
  void reset(const VertexFaces& faces, int vertex_count) {
    faces_ = &faces;
    first_.clear();
    share_.clear();
    for (int v = 0; v < vertex_count; ++v)  // (a full list may have lost faces)
      if (faces.count(v) > 3 && faces.count(v) < VertexFaces::kMaxFaces) {
        if (first_.empty()) first_.assign(vertex_count, -1);
        first_[v] = static_cast<int>(share_.size());
        share_.resize(share_.size() + faces.count(v), Vec3::Zero());
      }
  }
  bool degenerate(int v) const { return !first_.empty() && first_[v] >= 0; }
  /// Adds face's share d of dE/dv (ignored unless v is degenerate).
  void add(int face, int v, const Vec3& d) {
    if (!degenerate(v)) return;
    const int* f = faces_->of(v);
    for (int q = 0; q < faces_->count(v); ++q)
      if (f[q] == face) share_[first_[v] + q] += d;
  }
  /// The share of the q-th face through degenerate vertex v.
  const Vec3& share(int v, int q) const { return share_[first_[v] + q]; }

 private:
  const VertexFaces* faces_ = nullptr;
  std::vector<int> first_;  // by vertex: its first share, -1 unless degenerate
  std::vector<Vec3> share_;
};

// The planes of face f's corner at vertex v: f and the faces across the two
// edges of f's loop at v. False if an edge has no other face, or if the three
// planes do not meet in a point (two of them parallel, as where a bisector
// lies in a VOI tetrahedron's face).
inline bool corner_faces(const ConvexCell& piece, const VertexFaces& faces, int f, int v, int out[3]) {
  const int* loop = piece.face_begin(f);
  const int n = piece.face_size(f);
  const int k = static_cast<int>(std::find(loop, loop + n, v) - loop);
  if (k == n) return false;
  auto across = [&](int u) {  // the face other than f through u and v
    for (const int* g = faces.of(v); g != faces.of(v) + faces.count(v); ++g)
      if (*g != f && std::find(faces.of(u), faces.of(u) + faces.count(u), *g) != faces.of(u) + faces.count(u))
        return *g;
    return -1;
  };
  out[0] = f;
  out[1] = across(loop[(k + n - 1) % n]);
  out[2] = across(loop[(k + 1) % n]);
  if (out[1] < 0 || out[2] < 0 || out[1] == out[2]) return false;
  const Vec3 &n0 = piece.face_plane(out[0]).n, &n1 = piece.face_plane(out[1]).n, &n2 = piece.face_plane(out[2]).n;
  return std::abs(n0.dot(n1.cross(n2))) > tol::corner_planes_rel * n0.norm() * n1.norm() * n2.norm();
}

// The vertex terms: dE/dv (dEdv, by vertex of the piece) carried to the seeds.
// Vertex v solves phi_r(v) = n_r . v - d_r = 0 for its three planes, so
// dv = -A^-1 dphi (A's rows the n_r) and dE = -lambda . dphi with
// lambda = A^-T dE/dv. motion(face, v, dphi_i, dphi_k) gives, for a bisector
// face against seed k, the derivatives of phi(v) at fixed v in x_i and x_k.
// own gets dE_i/dx_i, cross dE_i/dx_k. At a degenerate vertex each face's
// share (shares) goes through its corner's planes.
template <class Motion>
void add_vertex_terms(const ConvexCell& piece, const VertexFaces& faces, const CornerShares& shares,
                      const std::vector<Vec3>& dEdv, NeighbourList neighbours, Vec3& own, Vec3* cross,
                      Motion&& motion) {
  auto carry = [&](int v, const int plane[3], const Vec3& dE) {
    bool moves = false;
    for (int r = 0; r < 3; ++r) moves |= piece.face_tag(plane[r]).kind() == PlaneKind::Bisector;
    if (!moves) return;
    // A^T lambda = dE/dv, i.e. sum_r lambda_r n_r = dE/dv; by Cramer's rule
    // lambda_r = (n_{r+1} x n_{r+2}) . dE/dv / (n_0 . (n_1 x n_2)).
    const Vec3 &n0 = piece.face_plane(plane[0]).n, &n1 = piece.face_plane(plane[1]).n,
               &n2 = piece.face_plane(plane[2]).n;
    const Vec3 c0 = n1.cross(n2), c1 = n2.cross(n0), c2 = n0.cross(n1);
    const double det = n0.dot(c0);
    if (!(std::abs(det) > 0)) return;
    const Vec3 lambda = Vec3(c0.dot(dE), c1.dot(dE), c2.dot(dE)) / det;
    for (int r = 0; r < 3; ++r) {
      const PlaneTag tag = piece.face_tag(plane[r]);
      if (tag.kind() != PlaneKind::Bisector) continue;
      Vec3 dphi_i, dphi_k;
      motion(plane[r], piece.vertex(v), dphi_i, dphi_k);
      own -= lambda[r] * dphi_i;
      const int slot = neighbours.slot(static_cast<int>(tag.id()));
      if (cross && slot >= 0) cross[slot] -= lambda[r] * dphi_k;
    }
  };
  for (int v = 0; v < piece.vertex_count(); ++v) {
    int plane[3];
    if (shares.degenerate(v)) {
      bool each = true;  // every face's corner has its own three planes
      for (int q = 0; q < faces.count(v) && each; ++q) each = corner_faces(piece, faces, faces.of(v)[q], v, plane);
      if (each) {
        for (int q = 0; q < faces.count(v); ++q) {
          corner_faces(piece, faces, faces.of(v)[q], v, plane);
          carry(v, plane, shares.share(v, q));
        }
        continue;
      }
    }
    if (defining_faces(piece, faces.of(v), faces.count(v), plane)) carry(v, plane, dEdv[v]);
  }
}

// dE/da carried to x_i for the foot a of x_i on a fixed plane (a wall or a
// VOI tetrahedron's face): the projection, da/dx_i = I - n n^T / |n|^2.
inline Vec3 fixed_foot_term(const Plane& plane, const Vec3& dEda) {
  return dEda - (plane.n.dot(dEda) / plane.n.squaredNorm()) * plane.n;
}

// What one tetrahedron T = (t_0..t_3) gives the chain rule: sum_f = E_T / |T|
// and dfdy[j] = dE_T/dt_j / |T| at fixed |T| (sum_q w_q l_qj df/dy).
struct TetTerms {
  double sum_f = 0;
  Vec3 dfdy[4] = {Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
};

// d|T|/dt_j (j = 1..3) for |T| = (t1 - t0) . ((t2 - t0) x (t3 - t0)) / 6; d|T|/dt_0 is minus their sum.
inline void volume_gradient(const Vec3 t[4], Vec3 dv[3]) {
  const Vec3 e1 = t[1] - t[0], e2 = t[2] - t[0], e3 = t[3] - t[0];
  dv[0] = e2.cross(e3) / 6, dv[1] = e3.cross(e1) / 6, dv[2] = e1.cross(e2) / 6;
}

// dE_T/dt_j of the fan tetrahedron (x_i, a, b, d) of volume vol from its
// terms, (b, d) an edge of `face`: x_i's share to own, the foot's to dEda, the
// edge's ends' to dEdv[ib], dEdv[id] (and to shares at degenerate vertices).
inline void add_tet_terms(const Vec3 t[4], double vol, const TetTerms& terms, int face, Vec3& own, Vec3& dEda, int ib,
                          int id, std::vector<Vec3>& dEdv, CornerShares& shares) {
  Vec3 dv[3];
  volume_gradient(t, dv);
  own += vol * terms.dfdy[0] - terms.sum_f * (dv[0] + dv[1] + dv[2]);
  dEda += vol * terms.dfdy[1] + terms.sum_f * dv[0];
  const Vec3 dEdb = vol * terms.dfdy[2] + terms.sum_f * dv[1], dEdd = vol * terms.dfdy[3] + terms.sum_f * dv[2];
  dEdv[ib] += dEdb;
  dEdv[id] += dEdd;
  shares.add(face, ib, dEdb);
  shares.add(face, id, dEdd);
}

}  // namespace cvtmesh::cell_motion
