#include "dual_cell.hpp"

#include <algorithm>
#include <cmath>

#include "cvtmesh/engine/tolerances.hpp"

namespace cvtmesh {

bool DualCell::build(const ConvexCell& start) {
  plane_.clear();
  tag_.clear();
  vertex_.clear();
  failed_ = false;
  const int nf = start.face_count(), nv = start.vertex_count();
  if (nf > kMaxPlanes || nf < 4) return false;
  // face_of[u * nv + w]: the face whose loop runs u -> w; after[v * 3 + q]:
  // the q-th face through v and the vertex after v on its loop.
  std::vector<int> face_of(static_cast<std::size_t>(nv) * nv, -1);
  std::vector<std::pair<int, int>> after(static_cast<std::size_t>(nv) * 3);
  std::vector<int> count(nv, 0);
  for (int f = 0; f < nf; ++f) {
    const int* loop = start.face_begin(f);
    const int n = start.face_size(f);
    for (int k = 0; k < n; ++k) {
      const int u = loop[k], w = loop[k + 1 == n ? 0 : k + 1];
      face_of[u * nv + w] = f;
      if (count[u] == 3) return false;
      after[u * 3 + count[u]++] = {f, w};
    }
  }
  // Around v, face g follows face f where g's loop runs back along f's edge
  // leaving v.
  auto next_face = [&](int v, int f) {
    for (int q = 0; q < 3; ++q)
      if (after[v * 3 + q].first == f) return face_of[after[v * 3 + q].second * nv + v];
    return -1;
  };
  for (int f = 0; f < nf; ++f) {
    plane_.push_back(start.face_plane(f));
    tag_.push_back(start.face_tag(f));
  }
  edge_.resize(static_cast<std::size_t>(kMaxPlanes) * kMaxPlanes);
  for (int v = 0; v < nv; ++v) {
    if (count[v] != 3) return false;
    const int a = after[v * 3].first, b = next_face(v, a), c = b < 0 ? -1 : next_face(v, b);
    if (b < 0 || c < 0 || next_face(v, c) != a) return false;
    add_vertex(a, b, c, start.vertex(v));
  }
  refresh_reach();
  return true;
}

void DualCell::assign(const DualCell& start) {
  plane_.assign(start.plane_.begin(), start.plane_.end());
  tag_.assign(start.tag_.begin(), start.tag_.end());
  vertex_.assign(start.vertex_.begin(), start.vertex_.end());
  reach_ = start.reach_;
  failed_ = start.failed_;
  edge_.resize(static_cast<std::size_t>(kMaxPlanes) * kMaxPlanes);
  for (std::size_t v = 0; v < vertex_.size(); ++v) link(static_cast<int>(v));
}

void DualCell::link(int v) {
  const std::int16_t* p = vertex_[v].plane;
  const auto id = static_cast<std::int16_t>(v);
  edge(p[0], p[1]) = edge(p[1], p[2]) = edge(p[2], p[0]) = id;
}

bool DualCell::lists(const Vertex& v, int a, int b) {
  const std::int16_t* p = v.plane;
  return (p[0] == a && p[1] == b) || (p[1] == a && p[2] == b) || (p[2] == a && p[0] == b);
}

int DualCell::add_vertex(int a, int b, int c, const Vec3& point) {
  vertex_.push_back({point, {static_cast<std::int16_t>(a), static_cast<std::int16_t>(b), static_cast<std::int16_t>(c)}});
  const int id = static_cast<int>(vertex_.size()) - 1;
  link(id);
  return id;
}

void DualCell::refresh_reach() {
  reach_ = 0;
  for (const Vertex& v : vertex_) reach_ = std::max(reach_, v.point.cwiseAbs().maxCoeff());
}

// The vertices beyond the plane form a disc of the dual; each edge from one
// of them to a kept vertex K, along planes x and y, gives the new vertex
// (x, y, N) on it, N the new plane, and the new vertices chain into face N
// through the plane each shares with the next. Vertices within the tolerance
// of the plane are kept, as ConvexCell::clip keeps them. Most planes offered
// to a cell miss it, so that case is one pass over the vertices.
ClipResult DualCell::clip(const Plane& plane, PlaneTag tag) {
  struct Scratch {
    std::vector<double> dist;
    std::vector<std::int16_t> fresh;     // the new vertices
    std::vector<std::int16_t> by_first;  // by plane x: the new vertex (x, ., N)
  };
  thread_local Scratch sc;
  const int nv = static_cast<int>(vertex_.size());
  sc.dist.resize(nv);
  double* dist = sc.dist.data();
  const double eps = tol::clip_rel * (plane.n.norm() * reach_ + std::abs(plane.d));
  double far = -1, near = 1;
  for (int v = 0; v < nv; ++v) {
    dist[v] = plane.eval(vertex_[v].point);
    far = std::max(far, dist[v]);
    near = std::min(near, dist[v]);
  }
  if (!(far > eps)) return ClipResult::Unchanged;
  if (!(near < -eps)) {
    vertex_.clear();
    return ClipResult::Vanished;
  }
  const int N = static_cast<int>(plane_.size());
  if (N == kMaxPlanes) {
    failed_ = true;
    return ClipResult::Clipped;
  }
  plane_.push_back(plane);
  tag_.push_back(tag);
  if (sc.by_first.size() < static_cast<std::size_t>(kMaxPlanes)) sc.by_first.assign(kMaxPlanes, -1);
  sc.fresh.clear();
  for (int t = 0; t < nv && !failed_; ++t) {
    if (dist[t] <= eps) continue;
    for (int r = 0; r < 3; ++r) {
      const int x = vertex_[t].plane[r], y = vertex_[t].plane[r == 2 ? 0 : r + 1];
      const int k = edge(y, x);
      if (k < 0 || k >= nv || !lists(vertex_[k], y, x)) {
        failed_ = true;
        break;
      }
      if (dist[k] > eps) continue;
      if (sc.by_first[x] >= 0) {  // face x cut twice: not one disc
        failed_ = true;
        break;
      }
      const double s = std::clamp(dist[k] / (dist[k] - dist[t]), 0.0, 1.0);
      const int id = add_vertex(x, y, N, vertex_[k].point + s * (vertex_[t].point - vertex_[k].point));
      sc.fresh.push_back(static_cast<std::int16_t>(id));
      sc.by_first[x] = static_cast<std::int16_t>(id);
    }
  }
  // Face N is one loop through every new vertex.
  const int m = static_cast<int>(sc.fresh.size());
  if (!failed_) {
    int steps = 0;
    int w = m == 0 ? -1 : sc.fresh.front();
    while (w >= 0 && steps <= m) {
      w = sc.by_first[vertex_[w].plane[1]];
      ++steps;
      if (w == sc.fresh.front()) break;
    }
    failed_ = m < 3 || w != sc.fresh.front() || steps != m;
  }
  for (const std::int16_t w : sc.fresh) sc.by_first[vertex_[w].plane[0]] = -1;
  if (failed_) return ClipResult::Clipped;
  // The vertices beyond go, each replaced by the last vertex (relinked).
  for (int t = nv - 1; t >= 0; --t) {
    if (dist[t] <= eps) continue;
    if (t != static_cast<int>(vertex_.size()) - 1) {
      vertex_[t] = vertex_.back();
      link(t);
    }
    vertex_.pop_back();
  }
  refresh_reach();
  return ClipResult::Clipped;
}

double DualCell::radius2(const Vec3& x) const {
  double r2 = 0;
  for (const Vertex& v : vertex_) r2 = std::max(r2, (v.point - x).squaredNorm());
  return r2;
}

// Face a's loop: from vertex (a, b, c) the next is the one that lists (b, a).
void DualCell::to_convex_cell(ConvexCell& out) const {
  thread_local std::vector<int> corner, loop;
  out.clear();
  if (vertex_.empty()) return;
  corner.assign(plane_.size(), -1);
  for (std::size_t v = 0; v < vertex_.size(); ++v) {
    out.add_vertex(vertex_[v].point);
    for (const std::int16_t p : vertex_[v].plane) corner[p] = static_cast<int>(v);
  }
  const int nv = static_cast<int>(vertex_.size());
  for (int a = 0; a < static_cast<int>(plane_.size()); ++a) {
    if (corner[a] < 0) continue;
    loop.clear();
    int v = corner[a];
    do {
      loop.push_back(v);
      const std::int16_t* p = vertex_[v].plane;
      const int b = p[0] == a ? p[1] : p[1] == a ? p[2] : p[0];
      v = edge(b, a);
    } while (v != corner[a] && static_cast<int>(loop.size()) <= nv);
    if (loop.size() >= 3) out.add_face(loop.data(), static_cast<int>(loop.size()), plane_[a], tag_[a]);
  }
}

}  // namespace cvtmesh
