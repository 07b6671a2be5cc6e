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
#include "cvtmesh/engine/vertex_faces.hpp"

namespace cvtmesh::cell_motion {

// The slot of neighbour k among seed i's neighbours, or -1.
inline int neighbour_slot(const Neighbours& neighbours, int i, int k) {
  const int* slot = std::lower_bound(neighbours.begin(i), neighbours.end(i), k);
  return slot != neighbours.end(i) && *slot == k ? static_cast<int>(slot - neighbours.begin(i)) : -1;
}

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

// The vertex terms: dE/dv (dEdv, by vertex of the piece) carried to the seeds.
// Vertex v solves phi_r(v) = n_r . v - d_r = 0 for its three planes, so
// dv = -A^-1 dphi (A's rows the n_r) and dE = -lambda . dphi with
// lambda = A^-T dE/dv. motion(face, v, dphi_i, dphi_k) gives, for a bisector
// face against seed k, the derivatives of phi(v) at fixed v in x_i and x_k.
// own gets dE_i/dx_i, cross dE_i/dx_k.
template <class Motion>
void add_vertex_terms(const ConvexCell& piece, const VertexFaces& faces, int i, const std::vector<Vec3>& dEdv,
                      const Neighbours& neighbours, Vec3& own, Vec3* cross, Motion&& motion) {
  for (int v = 0; v < piece.vertex_count(); ++v) {
    int plane[3];
    if (!defining_faces(piece, faces.of(v), faces.count(v), plane)) continue;
    bool moves = false;
    for (int r = 0; r < 3; ++r) moves |= piece.face_tag(plane[r]).kind() == PlaneKind::Bisector;
    if (!moves) continue;
    // A^T lambda = dE/dv, i.e. sum_r lambda_r n_r = dE/dv; by Cramer's rule
    // lambda_r = (n_{r+1} x n_{r+2}) . dE/dv / (n_0 . (n_1 x n_2)).
    const Vec3 &n0 = piece.face_plane(plane[0]).n, &n1 = piece.face_plane(plane[1]).n,
               &n2 = piece.face_plane(plane[2]).n;
    const Vec3 c0 = n1.cross(n2), c1 = n2.cross(n0), c2 = n0.cross(n1);
    const double det = n0.dot(c0);
    if (!(std::abs(det) > 0)) continue;
    const Vec3 lambda = Vec3(c0.dot(dEdv[v]), c1.dot(dEdv[v]), c2.dot(dEdv[v])) / det;
    for (int r = 0; r < 3; ++r) {
      const PlaneTag tag = piece.face_tag(plane[r]);
      if (tag.kind() != PlaneKind::Bisector) continue;
      Vec3 dphi_i, dphi_k;
      motion(plane[r], piece.vertex(v), dphi_i, dphi_k);
      own -= lambda[r] * dphi_i;
      const int slot = neighbour_slot(neighbours, i, static_cast<int>(tag.id()));
      if (cross && slot >= 0) cross[slot] -= lambda[r] * dphi_k;
    }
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
// terms: x_i's share to own, the foot's to dEda, the edge's ends' to dEdb, dEdd.
inline void add_tet_terms(const Vec3 t[4], double vol, const TetTerms& terms, Vec3& own, Vec3& dEda, Vec3& dEdb,
                          Vec3& dEdd) {
  Vec3 dv[3];
  volume_gradient(t, dv);
  own += vol * terms.dfdy[0] - terms.sum_f * (dv[0] + dv[1] + dv[2]);
  dEda += vol * terms.dfdy[1] + terms.sum_f * dv[0];
  dEdb += vol * terms.dfdy[2] + terms.sum_f * dv[1];
  dEdd += vol * terms.dfdy[3] + terms.sum_f * dv[2];
}

}  // namespace cvtmesh::cell_motion
