#include "interface_faces.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <iterator>
#include <tuple>
#include <unordered_map>
#include <vector>

#include "cvtmesh/engine/tolerances.hpp"
#include "cvtmesh/postprocess/cell_geometry.hpp"
#include "cvtmesh/postprocess/quality.hpp"

namespace cvtmesh {

namespace {

using Vec2 = Eigen::Vector2d;

// The line an edge of a piece lies on, within its triangle: the bisector of
// two or more seeds (their atoms), or an edge of the triangle (its atom).
struct Line {
  std::vector<std::int64_t> atoms;
  bool triangle_edge = false;
};

std::vector<std::int64_t> atoms_of(const Key& k) {
  std::vector<std::int64_t> a;
  for (std::int64_t x : k)
    if (x != kNone) a.push_back(x);
  return a;
}

Line line_of(const Key& u, const Key& v) {
  const std::vector<std::int64_t> a = atoms_of(u), b = atoms_of(v);
  std::vector<std::int64_t> common;
  std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(common));
  Line line;
  for (std::int64_t x : common)
    if (atom_kind(x) == kEdge) return Line{{x}, true};
  for (std::int64_t x : common)
    if (atom_kind(x) == kSeed) line.atoms.push_back(x);
  if (line.atoms.size() >= 2) return line;
  // Along an edge of the triangle, from or to one of its corners.
  for (const auto* k : {&a, &b})
    for (std::int64_t x : *k)
      if (atom_kind(x) == kEdge) return Line{{x}, true};
  std::vector<int> corners;
  for (const auto* k : {&a, &b})
    for (std::int64_t x : *k)
      if (atom_kind(x) == kPoint) corners.push_back(static_cast<int>(atom_id(x)));
  if (corners.size() == 2) return Line{{atom(kEdge, edge_id(corners[0], corners[1]))}, true};
  return line;
}

struct Vertex {
  Key key;
  Vec3 x;
  Vec2 q;
};

// A convex loop and, for each vertex, the line of its outgoing edge.
struct Loop {
  std::vector<Vertex> v;
  std::vector<Line> line;
};

struct Frame {
  Vec3 origin, u, w;
  Vec2 operator()(const Vec3& x) const { return {u.dot(x - origin), w.dot(x - origin)}; }
};

Loop make_loop(const InterfacePiece& p, const Frame& frame, bool reverse) {
  Loop l;
  const int n = static_cast<int>(p.key.size());
  for (int k = 0; k < n; ++k) {
    const int i = reverse ? n - 1 - k : k;
    l.v.push_back({p.key[i], p.position[i], frame(p.position[i])});
  }
  for (int k = 0; k < n; ++k) l.line.push_back(line_of(l.v[k].key, l.v[(k + 1) % n].key));
  return l;
}

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// The name of the point where lines a and b cross, within triangle `face`:
// that of a vertex of either loop whose name holds it (a vertex of one side
// that lies inside the other side's piece), else the triangle's (or the
// triangle edge's) atom with both lines' seeds.
Vertex crossing(const Line& a, const Line& b, int face, const Vec3& x, const Vec2& q,
                const std::vector<const Loop*>& sides) {
  std::vector<std::int64_t> atoms;
  if (a.triangle_edge || b.triangle_edge) {
    for (const Line* l : {&a, &b}) atoms.insert(atoms.end(), l->atoms.begin(), l->atoms.end());
  } else {
    atoms = a.atoms;
    atoms.insert(atoms.end(), b.atoms.begin(), b.atoms.end());
    atoms.push_back(atom(kFace, face));
  }
  const Key key = make_key(atoms);
  const std::vector<std::int64_t> want = atoms_of(key);
  for (const Loop* s : sides)
    for (const Vertex& v : s->v) {
      const std::vector<std::int64_t> have = atoms_of(v.key);
      if (std::includes(have.begin(), have.end(), want.begin(), want.end())) return v;
    }
  return {key, x, q};
}

// Sutherland-Hodgman: the part of `loop` on the left of the edge from q0 to q1.
Loop clip(const Loop& loop, const Vec2& q0, const Vec2& q1, const Line& by, int face,
          const std::vector<const Loop*>& sides) {
  Loop out;
  const int n = static_cast<int>(loop.v.size());
  const Vec2 d = q1 - q0;
  std::vector<double> s(n);
  for (int k = 0; k < n; ++k) s[k] = cross(d, loop.v[k].q - q0);
  for (int k = 0; k < n; ++k) {
    const int m = (k + 1) % n;
    const bool in = s[k] >= 0, next_in = s[m] >= 0;
    if (in) out.v.push_back(loop.v[k]), out.line.push_back(loop.line[k]);
    if (in == next_in) continue;
    const double t = s[k] / (s[k] - s[m]);
    const Vec3 x = loop.v[k].x + t * (loop.v[m].x - loop.v[k].x);
    const Vec2 q = loop.v[k].q + t * (loop.v[m].q - loop.v[k].q);
    out.v.push_back(crossing(loop.line[k], by, face, x, q, sides));
    out.line.push_back(in ? by : loop.line[k]);
  }
  return out;
}

}  // namespace

std::vector<InterfaceFace> refine_interfaces(std::vector<InterfacePiece> pieces) {
  std::sort(pieces.begin(), pieces.end(), [](const InterfacePiece& a, const InterfacePiece& b) {
    return std::tie(a.face, a.side, a.seed) < std::tie(b.face, b.side, b.seed);
  });
  std::vector<InterfaceFace> out;
  for (std::size_t first = 0, last; first < pieces.size(); first = last) {
    last = first;
    while (last < pieces.size() && pieces[last].face == pieces[first].face) ++last;
    const int face = pieces[first].face;
    std::size_t split = first;  // [first, split): the lower region's pieces
    while (split < last && pieces[split].side == pieces[first].side) ++split;
    if (split == last) continue;  // one side only: its cells vanished on the other
    Vec3 area = Vec3::Zero();
    for (std::size_t i = first; i < split; ++i) {
      const auto& x = pieces[i].position;
      for (std::size_t k = 1; k + 1 < x.size(); ++k) area += (x[k] - x[0]).cross(x[k + 1] - x[0]);
    }
    Frame frame;
    frame.origin = pieces[first].position[0];
    const Vec3 normal = area.normalized();
    frame.u = normal.unitOrthogonal();
    frame.w = normal.cross(frame.u);
    std::vector<Loop> lower, upper;
    for (std::size_t i = first; i < split; ++i) lower.push_back(make_loop(pieces[i], frame, false));
    // The other side's loops run the other way round the common normal.
    for (std::size_t i = split; i < last; ++i) upper.push_back(make_loop(pieces[i], frame, true));
    auto bounds = [](const Loop& l) {
      Eigen::AlignedBox2d b;
      for (const Vertex& v : l.v) b.extend(v.q);
      return b;
    };
    std::vector<Eigen::AlignedBox2d> upper_box;
    for (const Loop& l : upper) upper_box.push_back(bounds(l));
    for (std::size_t a = 0; a < lower.size(); ++a) {
      const Eigen::AlignedBox2d box_a = bounds(lower[a]);
      for (std::size_t b = 0; b < upper.size(); ++b) {
        if (!box_a.intersects(upper_box[b])) continue;
        const std::vector<const Loop*> sides = {&lower[a], &upper[b]};
        Loop piece = lower[a];
        const Loop& by = upper[b];
        const int m = static_cast<int>(by.v.size());
        for (int k = 0; k < m && piece.v.size() >= 3; ++k) {
          if (by.line[k].triangle_edge) continue;  // both pieces lie in the triangle
          piece = clip(piece, by.v[k].q, by.v[(k + 1) % m].q, by.line[k], face, sides);
        }
        InterfaceFace f{pieces[first + a].seed, pieces[split + b].seed, {}, {}};
        for (const Vertex& v : piece.v)
          if (f.key.empty() || (f.key.back() != v.key && f.key.front() != v.key))
            f.key.push_back(v.key), f.position.push_back(v.x);
        if (f.key.size() >= 3) out.push_back(std::move(f));
      }
    }
  }
  return out;
}

int merge_interface_faces(std::vector<InterfaceFace>& faces, const std::vector<Vec3>& centroid,
                          const BoundaryMerge& merge) {
  const double cos_bend = std::cos(merge.feature_angle * M_PI / 180);
  std::stable_sort(faces.begin(), faces.end(), [](const InterfaceFace& a, const InterfaceFace& b) {
    return std::tie(a.owner_seed, a.neighbour_seed) < std::tie(b.owner_seed, b.neighbour_seed);
  });
  int merged = 0;
  std::vector<InterfaceFace> out;
  for (std::size_t first = 0, last; first < faces.size(); first = last) {
    last = first;
    while (last < faces.size() && faces[last].owner_seed == faces[first].owner_seed &&
           faces[last].neighbour_seed == faces[first].neighbour_seed)
      ++last;
    if (last - first == 1) {
      out.push_back(std::move(faces[first]));
      continue;
    }
    const Vec3 &own = centroid[faces[first].owner_seed], &nei = centroid[faces[first].neighbour_seed];
    // The two cells' faces over local point ids.
    std::unordered_map<Key, int, KeyHash> id;
    std::vector<Key> key;
    std::vector<Vec3> position;
    std::vector<std::vector<int>> loop;
    for (std::size_t f = first; f < last; ++f) {
      std::vector<int> l;
      for (std::size_t k = 0; k < faces[f].key.size(); ++k) {
        const auto [it, fresh] = id.emplace(faces[f].key[k], static_cast<int>(key.size()));
        if (fresh) key.push_back(faces[f].key[k]), position.push_back(faces[f].position[k]);
        l.push_back(it->second);
      }
      loop.push_back(std::move(l));
    }
    auto normal = [&](const std::vector<int>& l) {
      return loop_area(position, l.data(), static_cast<int>(l.size())).normalized();
    };
    // Loops g and h joined along the edges they share, if that gives one simple loop.
    auto joined = [&](int g, int h, std::vector<int>& out_loop) {
      std::vector<std::pair<int, int>> e;
      for (const auto* l : {&loop[g], &loop[h]})
        for (std::size_t k = 0; k < l->size(); ++k) e.emplace_back((*l)[k], (*l)[(k + 1) % l->size()]);
      std::vector<std::vector<int>> rim = rim_loops(e);
      if (rim.size() != 1 || rim[0].size() + 2 > e.size()) return false;  // not sharing an edge, or not one loop
      if (!simple_loop(rim[0], position, loop_area(position, rim[0].data(), static_cast<int>(rim[0].size()))))
        return false;
      out_loop = std::move(rim[0]);
      return true;
    };
    // Pieces on coplanar triangles (a flat interface) make one planar face.
    for (bool again = true; again;) {
      again = false;
      for (std::size_t g = 0; g < loop.size() && !again; ++g)
        for (std::size_t h = g + 1; h < loop.size() && !again; ++h) {
          if (loop[g].empty() || loop[h].empty()) continue;
          const Vec3 n = normal(loop[g]);
          if ((n - normal(loop[h])).norm() > tol::coplanar_rel) continue;
          double size = 0;
          for (int v : loop[g]) size = std::max(size, (position[v] - position[loop[g][0]]).norm());
          bool flat = true;
          for (int v : loop[h]) flat = flat && std::abs(n.dot(position[v] - position[loop[g][0]])) <= tol::coplanar_rel * size;
          std::vector<int> j;
          if (!flat || !joined(static_cast<int>(g), static_cast<int>(h), j)) continue;
          loop[g] = std::move(j);
          loop[h].clear();
          again = true;
        }
    }
    auto skewness = [&](const std::vector<int>& l) {
      const int n = static_cast<int>(l.size());
      return face_skewness(position, l.data(), n, loop_centroid(position, l.data(), n),
                           loop_area(position, l.data(), n), own, &nei);
    };
    std::vector<double> skew;
    for (const auto& l : loop) skew.push_back(l.empty() ? 0 : skewness(l));
    std::vector<char> settled(loop.size(), 0);
    while (merge.max_skewness > 0) {
      int g = -1;
      for (std::size_t h = 0; h < loop.size(); ++h)
        if (!loop[h].empty() && !settled[h] && skew[h] > merge.max_skewness && (g < 0 || skew[h] > skew[g]))
          g = static_cast<int>(h);
      if (g < 0) break;
      const Vec3 ng = normal(loop[g]);
      int best = -1;
      std::vector<int> best_loop;
      double best_skew = skew[g];
      for (std::size_t h = 0; h < loop.size(); ++h) {
        if (static_cast<int>(h) == g || loop[h].empty() || ng.dot(normal(loop[h])) < cos_bend) continue;
        std::vector<int> j;
        if (!joined(g, static_cast<int>(h), j)) continue;
        const double s = skewness(j);
        if (s < best_skew) best = static_cast<int>(h), best_skew = s, best_loop = std::move(j);
      }
      if (best < 0) {
        settled[g] = 1;
        continue;
      }
      loop[best] = std::move(best_loop);
      skew[best] = best_skew;
      loop[g].clear();
      settled.assign(loop.size(), 0);
      ++merged;
    }
    for (const auto& l : loop) {
      if (l.empty()) continue;
      InterfaceFace f{faces[first].owner_seed, faces[first].neighbour_seed, {}, {}};
      for (int v : l) f.key.push_back(key[v]), f.position.push_back(position[v]);
      out.push_back(std::move(f));
    }
  }
  faces = std::move(out);
  return merged;
}

void insert_interface_points(PolyMesh& mesh, const std::vector<int>& interface_faces) {
  // The points of each cell's interface faces.
  std::vector<std::vector<int>> on_interface(mesh.cell_count());
  for (int f : interface_faces)
    for (int c : {mesh.owner[f], mesh.neighbour[f]})
      on_interface[c].insert(on_interface[c].end(), mesh.face_begin(f), mesh.face_begin(f) + mesh.face_size(f));
  for (auto& p : on_interface) {
    std::sort(p.begin(), p.end());
    p.erase(std::unique(p.begin(), p.end()), p.end());
  }
  std::vector<int> offset = {0}, points;
  std::vector<int> candidates;
  std::vector<std::pair<double, int>> inside;
  for (int f = 0; f < mesh.face_count(); ++f) {
    const int* loop = mesh.face_begin(f);
    const int n = mesh.face_size(f);
    candidates = on_interface[mesh.owner[f]];
    if (mesh.neighbour[f] >= 0) {
      const auto& more = on_interface[mesh.neighbour[f]];
      candidates.insert(candidates.end(), more.begin(), more.end());
    }
    for (int k = 0; k < n; ++k) {
      const int a = loop[k], b = loop[(k + 1) % n];
      points.push_back(a);
      if (candidates.empty()) continue;
      // Points inside the edge, to rounding (they were computed on its line).
      const Vec3 &pa = mesh.points[a], &pb = mesh.points[b];
      const Vec3 d = pb - pa;
      const double len2 = d.squaredNorm();
      const double tol = 1e-9 * std::sqrt(len2) + 1e-14 * pa.cwiseAbs().maxCoeff();
      inside.clear();
      for (int c : candidates) {
        if (c == a || c == b) continue;
        const Vec3 r = mesh.points[c] - pa;
        const double t = r.dot(d) / len2;
        if (t <= 1e-9 || t >= 1 - 1e-9 || (r - t * d).norm() > tol) continue;
        inside.emplace_back(t, c);
      }
      std::sort(inside.begin(), inside.end());
      inside.erase(std::unique(inside.begin(), inside.end(),
                               [](const auto& x, const auto& y) { return x.second == y.second; }),
                   inside.end());
      for (const auto& [t, c] : inside) points.push_back(c);
    }
    offset.push_back(static_cast<int>(points.size()));
  }
  mesh.face_offset = std::move(offset);
  mesh.face_points = std::move(points);
}

}  // namespace cvtmesh
