#include "cvtmesh/engine/domain.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "cvtmesh/engine/error.hpp"
#include "cvtmesh/engine/tolerances.hpp"

namespace cvtmesh {

namespace {

// Parity of the permutation sorting three distinct values.
int sort3(std::array<int, 3>& v) {
  int swaps = 0;
  if (v[0] > v[1]) std::swap(v[0], v[1]), ++swaps;
  if (v[1] > v[2]) std::swap(v[1], v[2]), ++swaps;
  if (v[0] > v[1]) std::swap(v[0], v[1]), ++swaps;
  return swaps % 2;
}

// Face k of a tet is opposite vertex k, oriented outwards (see ConvexCell::tetrahedron).
constexpr int kFace[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};

}  // namespace

Domain::Domain(std::string source, std::vector<Vec3> points, std::vector<std::array<int, 4>> tets,
               std::vector<int> region, const std::vector<SurfaceLabel>& surface_labels, bool convex_walls)
    : source_(std::move(source)), point_(std::move(points)), tet_(std::move(tets)),
      region_(std::move(region)) {
  validate_and_index();
  find_labels(surface_labels);
  if (convex_walls) find_walls();
}

std::array<Vec3, 4> Domain::tet_corners(int t) const {
  const auto& v = tet_[t];
  return {point_[v[0]], point_[v[1]], point_[v[2]], point_[v[3]]};
}

void Domain::validate_and_index() {
  auto fail = [&](const std::string& what) { throw InputError(source_ + ": " + what); };
  if (tet_.empty()) fail("the mesh has no tetrahedra");
  if (region_.empty()) region_.assign(tet_.size(), 0);
  if (region_.size() != tet_.size()) fail("region ids do not match the tetrahedra");
  for (const Vec3& p : point_)
    if (!p.allFinite()) fail("a point has a non-finite coordinate");

  bbox_ = Box::empty();
  for (const auto& t : tet_)
    for (int v : t) {
      if (v < 0 || v >= static_cast<int>(point_.size()))
        fail("tetrahedron refers to point " + std::to_string(v) + " out of range");
      bbox_.extend(point_[v]);
    }
  const double diag = bbox_.diagonal();
  const double vol_floor = tol::degenerate_tet_rel * diag * diag * diag;
  volume_ = 0;
  for (std::size_t t = 0; t < tet_.size(); ++t) {
    const auto c = tet_corners(static_cast<int>(t));
    const double v = tet_volume(c[0], c[1], c[2], c[3]);
    if (v < -vol_floor) fail("tetrahedron " + std::to_string(t + 1) + " is inverted (volume " +
                             std::to_string(v) + ")");
    if (v <= vol_floor) fail("tetrahedron " + std::to_string(t + 1) + " is degenerate (volume " +
                             std::to_string(v) + ")");
    volume_ += v;
  }

  // Faces: sort (sorted triple, tet, local face, parity) and group equal triples.
  struct Occ {
    std::array<int, 3> key;
    int tet, local, parity;
  };
  std::vector<Occ> occ;
  occ.reserve(4 * tet_.size());
  for (std::size_t t = 0; t < tet_.size(); ++t)
    for (int k = 0; k < 4; ++k) {
      std::array<int, 3> key = {tet_[t][kFace[k][0]], tet_[t][kFace[k][1]], tet_[t][kFace[k][2]]};
      const int parity = sort3(key);
      occ.push_back({key, static_cast<int>(t), k, parity});
    }
  std::sort(occ.begin(), occ.end(), [](const Occ& a, const Occ& b) {
    return a.key != b.key ? a.key < b.key : a.tet < b.tet;
  });
  tet_face_.assign(tet_.size(), {-1, -1, -1, -1});
  for (std::size_t i = 0; i < occ.size();) {
    std::size_t j = i;
    while (j < occ.size() && occ[j].key == occ[i].key) ++j;
    const int id = static_cast<int>(face_.size());
    face_.push_back(occ[i].key);
    if (j - i > 2)
      fail("face shared by more than two tetrahedra (" + std::to_string(occ[i].tet + 1) + ", " +
           std::to_string(occ[i + 1].tet + 1) + ", " + std::to_string(occ[i + 2].tet + 1) + ")");
    if (j - i == 2 && occ[i].parity == occ[i + 1].parity)
      fail("tetrahedra " + std::to_string(occ[i].tet + 1) + " and " +
           std::to_string(occ[i + 1].tet + 1) + " overlap across a shared face");
    face_boundary_.push_back(j - i == 1);
    for (std::size_t k = i; k < j; ++k) tet_face_[occ[k].tet][occ[k].local] = id;
    if (j - i == 1) {
      const auto& t = tet_[occ[i].tet];
      const int* f = kFace[occ[i].local];
      boundary_tri_.push_back({t[f[0]], t[f[1]], t[f[2]]});
      boundary_face_id_.push_back(id);
    }
    i = j;
  }

  // Closed edge-manifold boundary: every boundary edge in exactly two
  // boundary triangles, once in each direction.
  std::map<std::pair<int, int>, int> edge_use;
  for (const auto& tri : boundary_tri_)
    for (int k = 0; k < 3; ++k) ++edge_use[{tri[k], tri[(k + 1) % 3]}];
  for (const auto& [e, n] : edge_use) {
    const auto back = edge_use.find({e.second, e.first});
    if (n != 1 || back == edge_use.end() || back->second != 1) {
      std::ostringstream msg;
      msg << "the boundary is not a closed manifold surface at the edge between points "
          << e.first + 1 << " and " << e.second + 1;
      fail(msg.str());
    }
  }

  std::vector<Box> boxes(tet_.size());
  for (std::size_t t = 0; t < tet_.size(); ++t) {
    boxes[t] = Box::empty();
    for (int v : tet_[t]) boxes[t].extend(point_[v]);
  }
  tet_tree_ = BoxTree(std::move(boxes));
  std::vector<Box> tri_boxes(boundary_tri_.size());
  for (std::size_t i = 0; i < boundary_tri_.size(); ++i) {
    tri_boxes[i] = Box::empty();
    for (int v : boundary_tri_[i]) tri_boxes[i].extend(point_[v]);
  }
  boundary_tree_ = BoxTree(std::move(tri_boxes));
}

// Surface labels of the boundary triangles; labels on inner faces are ignored.
void Domain::find_labels(const std::vector<SurfaceLabel>& surface_labels) {
  std::map<std::array<int, 3>, int> label_of;
  for (const SurfaceLabel& s : surface_labels) {
    std::array<int, 3> key = s.triangle;
    sort3(key);
    label_of[key] = s.label;
  }
  boundary_label_.assign(boundary_tri_.size(), 0);
  for (std::size_t i = 0; i < boundary_tri_.size(); ++i) {
    const auto it = label_of.find(face_[boundary_face_id_[i]]);
    if (it != label_of.end()) boundary_label_[i] = it->second;
  }
}

// A VOI is treated as a convex polytope when its boundary triangles lie on at
// most 64 distinct planes, each of one surface label, and every point is
// inside all of them.
void Domain::find_walls() {
  const double diag = diagonal();
  std::vector<Plane> planes;
  std::vector<int> labels;
  for (std::size_t i = 0; i < boundary_tri_.size(); ++i) {
    const auto& tri = boundary_tri_[i];
    const Vec3 &a = point_[tri[0]], &b = point_[tri[1]], &c = point_[tri[2]];
    Vec3 n = (b - a).cross(c - a);
    n.normalize();
    const Plane pl{n, n.dot(a)};
    std::size_t j = 0;
    while (j < planes.size() &&
           !((planes[j].n - pl.n).norm() < tol::coplanar_rel && std::abs(planes[j].d - pl.d) < tol::coplanar_rel * diag))
      ++j;
    if (j == planes.size()) {
      planes.push_back(pl);
      labels.push_back(boundary_label_[i]);
    }
    if (labels[j] != boundary_label_[i] || planes.size() > 64) return;
  }
  for (const Plane& pl : planes)
    for (const Vec3& p : point_)
      if (pl.eval(p) > tol::coplanar_rel * diag) return;
  Box big = bbox_;
  big.lo -= Vec3::Constant(0.1 * diag);
  big.hi += Vec3::Constant(0.1 * diag);
  ConvexCell hull = ConvexCell::box(big, 1000);
  for (std::size_t j = 0; j < planes.size(); ++j) hull.clip(planes[j], PlaneTag::wall(j));
  for (int f = 0; f < hull.face_count(); ++f)
    if (hull.face_tag(f).id() >= 1000) return;  // the enclosing box survived: not closed
  if (std::abs(hull.volume() - volume_) > 1e-9 * volume_) return;
  wall_ = std::move(planes);
  wall_label_ = std::move(labels);
  hull_ = std::move(hull);
}

int Domain::locate(const Vec3& y) const {
  int found = -1;
  const double eps = 1e-12;
  tet_tree_.query(y, [&](int t) {
    if (found >= 0) return;
    const auto c = tet_corners(t);
    const double vol = tet_volume(c[0], c[1], c[2], c[3]);
    const double l0 = tet_volume(y, c[1], c[2], c[3]) / vol;
    const double l1 = tet_volume(c[0], y, c[2], c[3]) / vol;
    const double l2 = tet_volume(c[0], c[1], y, c[3]) / vol;
    const double l3 = 1 - l0 - l1 - l2;
    if (l0 >= -eps && l1 >= -eps && l2 >= -eps && l3 >= -eps) found = t;
  });
  return found;
}

}  // namespace cvtmesh
