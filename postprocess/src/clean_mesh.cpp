#include "cvtmesh/postprocess/clean_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <tuple>

#include "cvtmesh/postprocess/cell_geometry.hpp"

namespace cvtmesh {

namespace {

constexpr double kMinFlatness = 0.9;

struct Candidate {
  double rel;  // size relative to the cell size: the order of the welds
  int face;    // a sliver face, or -1
  int a, b;    // a tiny edge's points
};

class Welder {
 public:
  Welder(PolyMesh& mesh, std::vector<double> point_size, double max_shift)
      : mesh_(mesh), original_(mesh.points), point_size_(std::move(point_size)), max_shift_(max_shift) {
    const int nf = mesh.face_count();
    loop_.resize(nf);
    alive_.assign(nf, 1);
    faces_of_.resize(mesh.points.size());
    planes_.resize(mesh.points.size());
    members_.resize(mesh.points.size());
    rep_.resize(mesh.points.size());
    std::iota(rep_.begin(), rep_.end(), 0);
    for (std::size_t p = 0; p < members_.size(); ++p) members_[p] = {static_cast<int>(p)};
    cell_faces_ = mesh.cell_faces();
    for (int f = 0; f < nf; ++f) {
      loop_[f].assign(mesh.face_begin(f), mesh.face_begin(f) + mesh.face_size(f));
      for (int p : loop_[f]) {
        faces_of_[p].push_back(f);
        if (mesh.face_plane[f] >= 0) planes_[p].push_back(mesh.face_plane[f]);
      }
    }
    for (auto& pl : planes_) {
      std::sort(pl.begin(), pl.end());
      pl.erase(std::unique(pl.begin(), pl.end()), pl.end());
    }
  }

  const std::vector<int>& loop(int f) const { return loop_[f]; }
  bool alive(int f) const { return alive_[f]; }
  int find(int p) {
    while (rep_[p] != p) p = rep_[p] = rep_[rep_[p]];
    return p;
  }
  bool adjacent(int a, int b) const {
    for (int f : faces_of_[a]) {
      if (!alive_[f]) continue;
      const auto& l = loop_[f];
      for (std::size_t k = 0; k < l.size(); ++k)
        if ((l[k] == a && l[(k + 1) % l.size()] == b) || (l[k] == b && l[(k + 1) % l.size()] == a)) return true;
    }
    return false;
  }
  double length(int a, int b) const { return (mesh_.points[a] - mesh_.points[b]).norm(); }
  double shift(int p) const {
    double s = 0;
    for (int m : members_[p]) s = std::max(s, (mesh_.points[p] - original_[m]).norm() / point_size_[m]);
    return s;
  }

  /// Welds live points a and b into one; false (and no change) when not allowed.
  bool weld(int a, int b, int& removed) {
    // The target must lie on every boundary plane the other lies on.
    auto covers = [&](int t, int q) {
      return std::includes(planes_[t].begin(), planes_[t].end(), planes_[q].begin(), planes_[q].end());
    };
    if (!covers(a, b)) std::swap(a, b);
    if (!covers(a, b)) return false;
    Vec3 to = mesh_.points[a];
    if (planes_[a] == planes_[b] && planes_[a].size() <= 2)  // the midpoint stays on the same planes
      to = 0.5 * (mesh_.points[a] + mesh_.points[b]);
    for (int p : {a, b})
      for (int m : members_[p])
        if ((to - original_[m]).norm() > max_shift_ * point_size_[m]) return false;

    std::vector<int> faces;
    for (int q : {a, b})
      for (int f : faces_of_[q])
        if (alive_[f]) faces.push_back(f);
    std::sort(faces.begin(), faces.end());
    faces.erase(std::unique(faces.begin(), faces.end()), faces.end());

    std::vector<std::vector<int>> next(faces.size());
    for (std::size_t k = 0; k < faces.size(); ++k) {
      for (int p : loop_[faces[k]]) {
        const int m = p == b ? a : p;
        if (next[k].empty() || next[k].back() != m) next[k].push_back(m);
      }
      while (next[k].size() > 1 && next[k].front() == next[k].back()) next[k].pop_back();
      if (std::count(next[k].begin(), next[k].end(), a) > 1) return false;  // pinched
    }

    std::vector<Vec3> before(faces.size());
    for (std::size_t k = 0; k < faces.size(); ++k) before[k] = area(loop_[faces[k]]);
    const Vec3 from = mesh_.points[a];
    mesh_.points[a] = to;
    bool ok = true;
    for (std::size_t k = 0; k < faces.size() && ok; ++k)
      ok = next[k].size() < 3 || (area(next[k]).dot(before[k]) > 0 && flatness(next[k]) >= kMinFlatness);
    ok = ok && cells_stay_valid(faces, next);
    if (!ok) {
      mesh_.points[a] = from;
      return false;
    }
    for (std::size_t k = 0; k < faces.size(); ++k) {
      const int f = faces[k];
      loop_[f] = std::move(next[k]);
      if (loop_[f].size() < 3) {
        alive_[f] = 0;
        ++removed;
      }
    }
    rep_[b] = a;
    members_[a].insert(members_[a].end(), members_[b].begin(), members_[b].end());
    members_[b].clear();
    faces_of_[a].insert(faces_of_[a].end(), faces_of_[b].begin(), faces_of_[b].end());
    faces_of_[b].clear();
    auto& fa = faces_of_[a];
    std::sort(fa.begin(), fa.end());
    fa.erase(std::unique(fa.begin(), fa.end()), fa.end());
    return true;
  }

  /// Writes the live faces and used points back into the mesh.
  void compact() {
    std::vector<int> id(mesh_.points.size(), -1);
    PolyMesh out;
    out.cell_seed = std::move(mesh_.cell_seed);
    out.cell_region = std::move(mesh_.cell_region);
    out.label_name = std::move(mesh_.label_name);
    for (int f = 0; f < static_cast<int>(loop_.size()); ++f) {
      if (!alive_[f]) continue;
      for (int p : loop_[f]) {
        if (id[p] < 0) {
          id[p] = static_cast<int>(out.points.size());
          out.points.push_back(mesh_.points[p]);
        }
        out.face_points.push_back(id[p]);
      }
      out.face_offset.push_back(static_cast<int>(out.face_points.size()));
      out.owner.push_back(mesh_.owner[f]);
      out.neighbour.push_back(mesh_.neighbour[f]);
      out.face_plane.push_back(mesh_.face_plane[f]);
      out.face_label.push_back(mesh_.face_label[f]);
    }
    mesh_ = std::move(out);
  }

 private:
  Vec3 area(const std::vector<int>& l) const { return loop_area(mesh_.points, l.data(), static_cast<int>(l.size())); }
  Vec3 mean(const std::vector<int>& l) const {
    Vec3 m = Vec3::Zero();
    for (int p : l) m += mesh_.points[p];
    return m / static_cast<double>(l.size());
  }
  // |area vector| / sum of the fan triangles' areas: 1 for a flat convex face.
  double flatness(const std::vector<int>& l) const {
    const Vec3 m = mean(l);
    double sum = 0;
    const std::size_t n = l.size();
    for (std::size_t k = 0; k < n; ++k)
      sum += 0.5 * (mesh_.points[l[k]] - m).cross(mesh_.points[l[(k + 1) % n]] - m).norm();
    return sum > 0 ? area(l).norm() / sum : 0;
  }

  bool cells_stay_valid(const std::vector<int>& faces, const std::vector<std::vector<int>>& next) const {
    std::vector<int> cells;
    for (int f : faces) {
      cells.push_back(mesh_.owner[f]);
      if (mesh_.neighbour[f] >= 0) cells.push_back(mesh_.neighbour[f]);
    }
    std::sort(cells.begin(), cells.end());
    cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
    for (int c : cells) {
      std::vector<std::pair<const std::vector<int>*, bool>> cf;  // loop, outward
      for (int f : cell_faces_[c]) {
        if (!alive_[f]) continue;
        const auto it = std::lower_bound(faces.begin(), faces.end(), f);
        const std::vector<int>& l = it != faces.end() && *it == f ? next[it - faces.begin()] : loop_[f];
        if (l.size() >= 3) cf.emplace_back(&l, mesh_.owner[f] == c);
      }
      if (cf.size() < 4) return false;
      Vec3 centre = Vec3::Zero();
      for (const auto& [l, out] : cf) centre += mean(*l);
      centre /= static_cast<double>(cf.size());
      std::vector<std::pair<int, int>> edges;
      for (const auto& [l, out] : cf) {
        const double pyramid = area(*l).dot(mean(*l) - centre) * (out ? 1 : -1);
        if (!(pyramid > 0)) return false;  // checkMesh's face pyramids
        const std::size_t n = l->size();
        for (std::size_t j = 0; j < n; ++j) {
          const int p = (*l)[j], q = (*l)[(j + 1) % n];
          edges.push_back(out ? std::make_pair(p, q) : std::make_pair(q, p));
        }
      }
      std::sort(edges.begin(), edges.end());
      if (std::adjacent_find(edges.begin(), edges.end()) != edges.end()) return false;
      for (const auto& [p, q] : edges)
        if (!std::binary_search(edges.begin(), edges.end(), std::make_pair(q, p))) return false;
    }
    return true;
  }

  PolyMesh& mesh_;
  const std::vector<Vec3> original_;
  const std::vector<double> point_size_;
  const double max_shift_;
  std::vector<std::vector<int>> loop_;
  std::vector<char> alive_;
  std::vector<std::vector<int>> faces_of_;
  std::vector<std::vector<int>> planes_;   // boundary planes through each point
  std::vector<std::vector<int>> members_;  // original points welded into each point
  std::vector<std::vector<int>> cell_faces_;
  std::vector<int> rep_;
};

}  // namespace

CleanReport clean_mesh(PolyMesh& mesh, const CleanOptions& options) {
  CleanReport report;
  if (options.sliver_face <= 0 && options.tiny_edge <= 0) return report;
  const auto moments = all_cell_moments(mesh);
  std::vector<double> size(mesh.cell_count());
  for (int c = 0; c < mesh.cell_count(); ++c) size[c] = std::cbrt(std::max(moments[c].volume, 0.0));

  std::vector<Candidate> todo;
  std::vector<double> point_size(mesh.points.size(), HUGE_VAL);
  for (int f = 0; f < mesh.face_count(); ++f) {
    const double h = mesh.neighbour[f] >= 0 ? std::min(size[mesh.owner[f]], size[mesh.neighbour[f]])
                                            : size[mesh.owner[f]];
    const int* l = mesh.face_begin(f);
    const int n = mesh.face_size(f);
    for (int k = 0; k < n; ++k) point_size[l[k]] = std::min(point_size[l[k]], h);
    const double area = loop_area(mesh.points, l, n).norm();
    if (area < options.sliver_face * h * h) todo.push_back({std::sqrt(area) / h, f, -1, -1});
    for (int k = 0; k < n; ++k) {
      const int a = l[k], b = l[(k + 1) % n];
      const double len = (mesh.points[a] - mesh.points[b]).norm();
      if (a < b && len < options.tiny_edge * h) todo.push_back({len / h, -1, a, b});
    }
  }
  // Edge lengths are compared with the smallest cell around them.
  auto edge_limit = [&](int a, int b) { return options.tiny_edge * std::min(point_size[a], point_size[b]); };
  std::sort(todo.begin(), todo.end(), [](const Candidate& x, const Candidate& y) {
    return std::tie(x.rel, x.face, x.a, x.b) < std::tie(y.rel, y.face, y.a, y.b);
  });

  Welder w(mesh, point_size, options.max_shift);
  for (const Candidate& c : todo) {
    if (c.face < 0) {
      const int a = w.find(c.a), b = w.find(c.b);
      if (a == b || !w.adjacent(a, b) || w.length(a, b) >= edge_limit(c.a, c.b)) continue;
      if (w.weld(a, b, report.faces_removed)) ++report.edges_welded;
      else ++report.rejected;
      continue;
    }
    // A sliver face: weld its shortest edge until it is gone.
    while (w.alive(c.face)) {
      const auto& l = w.loop(c.face);
      int best = 0;
      for (std::size_t k = 1; k < l.size(); ++k)
        if (w.length(l[k], l[(k + 1) % l.size()]) < w.length(l[best], l[(best + 1) % l.size()])) best = static_cast<int>(k);
      if (!w.weld(l[best], l[(best + 1) % l.size()], report.faces_removed)) {
        ++report.rejected;
        break;
      }
    }
    if (!w.alive(c.face)) ++report.faces_welded;
  }
  for (std::size_t p = 0; p < mesh.points.size(); ++p)
    if (w.find(static_cast<int>(p)) == static_cast<int>(p)) report.max_shift = std::max(report.max_shift, w.shift(static_cast<int>(p)));
  w.compact();
  return report;
}

}  // namespace cvtmesh
