#include "cvtmesh/engine/convex_cell.hpp"

#include <algorithm>

#include "cvtmesh/engine/tolerances.hpp"

namespace cvtmesh {

ConvexCell ConvexCell::box(const Box& b, std::int64_t first_wall) {
  ConvexCell c;
  for (int k = 0; k < 8; ++k)
    c.vertex_.emplace_back(k & 1 ? b.hi.x() : b.lo.x(), k & 2 ? b.hi.y() : b.lo.y(),
                           k & 4 ? b.hi.z() : b.lo.z());
  // Loops counter-clockwise seen from outside.
  const int loops[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (int f = 0; f < 6; ++f) {
    c.begin_.push_back(static_cast<int>(c.loop_.size()));
    c.loop_.insert(c.loop_.end(), loops[f], loops[f] + 4);
    const int axis = f / 2;
    const bool upper = f % 2;
    Vec3 n = Vec3::Zero();
    n[axis] = upper ? 1.0 : -1.0;
    c.face_plane_.push_back(Plane{n, upper ? b.hi[axis] : -b.lo[axis]});
    c.face_tag_.push_back(PlaneTag::wall(first_wall + f));
  }
  c.begin_.push_back(static_cast<int>(c.loop_.size()));
  return c;
}

ConvexCell ConvexCell::tetrahedron(const std::array<Vec3, 4>& v,
                                   const std::array<PlaneTag, 4>& face_tag) {
  ConvexCell c;
  c.vertex_.assign(v.begin(), v.end());
  // For a positive tet (v0,v1,v2,v3), these loops are counter-clockwise from outside.
  const int loops[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
  for (int f = 0; f < 4; ++f) {
    c.begin_.push_back(static_cast<int>(c.loop_.size()));
    c.loop_.insert(c.loop_.end(), loops[f], loops[f] + 3);
    const Vec3& a = v[loops[f][0]];
    const Vec3 n = (v[loops[f][1]] - a).cross(v[loops[f][2]] - a);
    c.face_plane_.push_back(Plane{n, n.dot(a)});
    c.face_tag_.push_back(face_tag[f]);
  }
  c.begin_.push_back(static_cast<int>(c.loop_.size()));
  return c;
}

void ConvexCell::clear() {
  vertex_.clear();
  loop_.clear();
  begin_.clear();
  face_plane_.clear();
  face_tag_.clear();
  source_ = -1;
}

int ConvexCell::add_vertex(const Vec3& y) {
  vertex_.push_back(y);
  return static_cast<int>(vertex_.size()) - 1;
}

void ConvexCell::add_face(const int* loop, int n, const Plane& plane, PlaneTag tag) {
  if (begin_.empty()) begin_.push_back(0);
  loop_.insert(loop_.end(), loop, loop + n);
  begin_.push_back(static_cast<int>(loop_.size()));
  face_plane_.push_back(plane);
  face_tag_.push_back(tag);
}

// Sutherland-Hodgman on every face; the new face closes the hole this leaves.
// Vertices within a rounding tolerance of the plane are "on" it: kept as they
// are, never duplicated by a crossing, so a cut through vertices or edges adds
// no zero-length edge. The hole's rim is the set of output edges lying in the
// plane whose reverse no output face uses; the new face walks them reversed.
ClipResult ConvexCell::clip(const Plane& plane, PlaneTag tag) {
  // Scratch buffers reused from clip to clip (bound once: each thread_local
  // access costs a lookup); the result is built in a scratch cell and swapped in.
  struct Crossing {
    int inside, id, next;  // next: the following crossing on the same outside vertex
  };
  struct Scratch {
    std::vector<double> dist;
    std::vector<int> side;  // -1 in, 0 on, +1 out
    std::vector<int> new_index;
    std::vector<char> on_plane;  // by new vertex id
    std::vector<Crossing> crossing;
    std::vector<int> first_crossing;  // by outside vertex, the head of its crossings
    std::vector<std::pair<int, int>> rim;  // output edges in the plane
    std::vector<int> next;
    ConvexCell out;
  };
  thread_local Scratch scratch;
  Scratch& sc = scratch;
  const int nv = vertex_count();
  sc.dist.resize(nv);
  sc.side.resize(nv);
  sc.new_index.resize(nv);
  double* dist = sc.dist.data();
  int* side = sc.side.data();
  int* new_index = sc.new_index.data();
  double reach = 0;
  for (int v = 0; v < nv; ++v) {
    dist[v] = plane.eval(vertex_[v]);
    reach = std::max(reach, vertex_[v].cwiseAbs().maxCoeff());
  }
  const double eps = tol::clip_rel * (plane.n.norm() * reach + std::abs(plane.d));
  int outside = 0, inside = 0;
  for (int v = 0; v < nv; ++v) {
    side[v] = dist[v] > eps ? 1 : dist[v] < -eps ? -1 : 0;
    outside += side[v] > 0;
    inside += side[v] < 0;
  }
  if (outside == 0) return ClipResult::Unchanged;
  if (inside == 0) {
    *this = ConvexCell();
    return ClipResult::Vanished;
  }

  ConvexCell& out = sc.out;
  out.vertex_.clear();
  out.loop_.clear();
  out.begin_.clear();
  out.face_plane_.clear();
  out.face_tag_.clear();
  std::vector<char>& on_plane = sc.on_plane;
  on_plane.clear();
  for (int v = 0; v < nv; ++v) {
    new_index[v] = side[v] > 0 ? -1 : static_cast<int>(out.vertex_.size());
    if (side[v] <= 0) {
      out.vertex_.push_back(vertex_[v]);
      on_plane.push_back(side[v] == 0);
    }
  }
  // Each cut edge is met twice, once from each of its faces: the new vertex is
  // made at the first meeting and found again, among the few crossings of the
  // edge's outside vertex, at the second.
  std::vector<Crossing>& crossing = sc.crossing;
  crossing.clear();
  sc.first_crossing.assign(nv, -1);
  int* first_crossing = sc.first_crossing.data();
  auto crossing_vertex = [&](int a, int b) {
    const int in = side[a] < 0 ? a : b, outv = side[a] < 0 ? b : a;
    for (int c = first_crossing[outv]; c >= 0; c = crossing[c].next)
      if (crossing[c].inside == in) return crossing[c].id;
    // Interpolated from the lower index, whichever face meets the edge first.
    const int lo = std::min(a, b), hi = std::max(a, b);
    const double t = dist[lo] / (dist[lo] - dist[hi]);
    const int id = static_cast<int>(out.vertex_.size());
    out.vertex_.push_back(vertex_[lo] + t * (vertex_[hi] - vertex_[lo]));
    on_plane.push_back(1);
    crossing.push_back({in, id, first_crossing[outv]});
    first_crossing[outv] = static_cast<int>(crossing.size()) - 1;
    return id;
  };

  std::vector<std::pair<int, int>>& rim = sc.rim;
  rim.clear();
  for (int f = 0; f < face_count(); ++f) {
    const int* loop = face_begin(f);
    const int n = face_size(f);
    const int start = static_cast<int>(out.loop_.size());
    for (int k = 0, b = loop[0], a; k < n; ++k) {
      a = b;
      b = loop[k + 1 == n ? 0 : k + 1];
      if (side[a] <= 0) out.loop_.push_back(new_index[a]);
      if (side[a] * side[b] < 0) out.loop_.push_back(crossing_vertex(a, b));
    }
    const int kept = static_cast<int>(out.loop_.size()) - start;
    if (kept < 3) {
      out.loop_.resize(start);
      continue;
    }
    const int* kept_loop = out.loop_.data() + start;
    for (int k = 0; k < kept; ++k) {
      const int u = kept_loop[k], w = kept_loop[k + 1 == kept ? 0 : k + 1];
      if (on_plane[u] && on_plane[w]) rim.emplace_back(u, w);
    }
    out.begin_.push_back(start);
    out.face_plane_.push_back(face_plane_[f]);
    out.face_tag_.push_back(face_tag_[f]);
  }
  // next[w] = u for each unpaired rim edge u->w: the new face walks w->u.
  std::vector<int>& next = sc.next;
  next.assign(out.vertex_.size(), -1);
  int first = -1, edges = 0;
  for (const auto& [u, w] : rim) {
    bool paired = false;
    for (const auto& [u2, w2] : rim) paired |= (u2 == w && w2 == u);
    if (paired) continue;
    next[w] = u;
    first = w;
    ++edges;
  }
  if (first >= 0) {
    const int start = static_cast<int>(out.loop_.size());
    int v = first;
    for (int guard = 0; guard <= edges; ++guard) {
      out.loop_.push_back(v);
      v = next[v];
      if (v < 0 || v == first) break;
    }
    if (v == first && static_cast<int>(out.loop_.size()) - start >= 3) {
      out.begin_.push_back(start);
      out.face_plane_.push_back(plane);
      out.face_tag_.push_back(tag);
    } else {
      out.loop_.resize(start);
    }
  }
  out.begin_.push_back(static_cast<int>(out.loop_.size()));
  if (out.face_plane_.size() < 4) {
    *this = ConvexCell();
    return ClipResult::Vanished;
  }
  out.source_ = source_;
  swap(out);
  return ClipResult::Clipped;
}

void ConvexCell::swap(ConvexCell& other) {
  vertex_.swap(other.vertex_);
  loop_.swap(other.loop_);
  begin_.swap(other.begin_);
  face_plane_.swap(other.face_plane_);
  face_tag_.swap(other.face_tag_);
  std::swap(source_, other.source_);
}

Vec3 ConvexCell::vertex_mean() const {
  Vec3 c = Vec3::Zero();
  for (const Vec3& v : vertex_) c += v;
  return vertex_.empty() ? c : Vec3(c / static_cast<double>(vertex_.size()));
}

double ConvexCell::volume() const {
  const Vec3 c = vertex_mean();
  double vol = 0;
  for (int f = 0; f < face_count(); ++f) {
    const int* loop = face_begin(f);
    for (int k = 1; k + 1 < face_size(f); ++k)
      vol += tet_volume(c, vertex_[loop[0]], vertex_[loop[k]], vertex_[loop[k + 1]]);
  }
  return vol;
}

Box ConvexCell::bounding_box() const {
  Box b = Box::empty();
  for (const Vec3& v : vertex_) b.extend(v);
  return b;
}

}  // namespace cvtmesh
