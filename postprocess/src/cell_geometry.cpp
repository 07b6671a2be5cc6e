#include "cvtmesh/postprocess/cell_geometry.hpp"

#include <Eigen/Core>
#include <algorithm>

#include "cvtmesh/engine/parallel.hpp"

namespace cvtmesh {

namespace {

Vec3 loop_mean(const std::vector<Vec3>& points, const int* loop, int n) {
  Vec3 m = Vec3::Zero();
  for (int k = 0; k < n; ++k) m += points[loop[k]];
  return m / n;
}

}  // namespace

Vec3 loop_area(const std::vector<Vec3>& points, const int* loop, int n) {
  const Vec3 m = loop_mean(points, loop, n);
  Vec3 a = Vec3::Zero();
  for (int k = 0; k < n; ++k) a += (points[loop[k]] - m).cross(points[loop[(k + 1) % n]] - m);
  return 0.5 * a;
}

Vec3 loop_centroid(const std::vector<Vec3>& points, const int* loop, int n) {
  const Vec3 m = loop_mean(points, loop, n);
  const Vec3 normal = loop_area(points, loop, n);
  Vec3 c = Vec3::Zero();
  double total = 0;
  for (int k = 0; k < n; ++k) {
    const Vec3 &a = points[loop[k]], &b = points[loop[(k + 1) % n]];
    const double w = (a - m).cross(b - m).dot(normal);  // signed, so folded fans still sum right
    c += w * (m + a + b) / 3.0;
    total += w;
  }
  return total != 0 ? Vec3(c / total) : m;
}

// Tetrahedra (o, m_f, a, b): o the mean of the face means, m_f a face's mean.
// int_T |y - o|^2 = V/20 (sum |v_i|^2 + |sum v_i|^2), vertices relative to o.
CellMoments cell_moments(const PolyMesh& mesh, const std::vector<int>& faces, const std::vector<char>& outward) {
  CellMoments r;
  if (faces.empty()) return r;
  std::vector<Vec3> mean(faces.size());
  Vec3 o = Vec3::Zero();
  for (std::size_t k = 0; k < faces.size(); ++k) {
    mean[k] = loop_mean(mesh.points, mesh.face_begin(faces[k]), mesh.face_size(faces[k]));
    o += mean[k];
  }
  o /= static_cast<double>(faces.size());
  Vec3 first = Vec3::Zero();
  double second = 0;
  for (std::size_t k = 0; k < faces.size(); ++k) {
    const int* loop = mesh.face_begin(faces[k]);
    const int n = mesh.face_size(faces[k]);
    const Vec3 m = mean[k] - o;
    for (int j = 0; j < n; ++j) {
      Vec3 a = mesh.points[loop[j]] - o, b = mesh.points[loop[(j + 1) % n]] - o;
      if (!outward[k]) std::swap(a, b);
      const double v = m.dot(a.cross(b)) / 6.0;
      r.volume += v;
      first += v * (m + a + b) / 4.0;
      second += v / 20.0 * (m.squaredNorm() + a.squaredNorm() + b.squaredNorm() + (m + a + b).squaredNorm());
    }
  }
  const Vec3 shift = r.volume != 0 ? Vec3(first / r.volume) : Vec3::Zero();
  r.centroid = o + shift;
  r.second_moment = second - r.volume * shift.squaredNorm();
  return r;
}

std::vector<CellMoments> all_cell_moments(const PolyMesh& mesh) {
  const auto faces = mesh.cell_faces();
  std::vector<CellMoments> out(mesh.cell_count());
  parallel_for(out.size(), [&](std::size_t c) {
    std::vector<char> outward(faces[c].size());
    for (std::size_t k = 0; k < faces[c].size(); ++k) outward[k] = mesh.owner[faces[c][k]] == static_cast<int>(c);
    out[c] = cell_moments(mesh, faces[c], outward);
  });
  return out;
}

std::vector<std::vector<int>> rim_loops(const std::vector<std::pair<int, int>>& e) {
  std::vector<std::pair<int, int>> rim;
  for (const auto& [a, b] : e)
    if (std::find(e.begin(), e.end(), std::make_pair(b, a)) == e.end()) rim.emplace_back(a, b);
  std::vector<char> used(rim.size(), 0);
  std::vector<std::vector<int>> loops;
  for (std::size_t s = 0; s < rim.size(); ++s) {
    if (used[s]) continue;
    std::vector<int> loop;
    std::size_t cur = s;
    while (!used[cur]) {
      used[cur] = 1;
      loop.push_back(rim[cur].first);
      const int head = rim[cur].second;
      std::size_t nxt = cur;
      for (std::size_t t = 0; t < rim.size(); ++t)
        if (!used[t] && rim[t].first == head) {
          nxt = t;
          break;
        }
      if (nxt == cur) break;
      cur = nxt;
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

bool simple_loop(const std::vector<int>& loop, const std::vector<Vec3>& position, const Vec3& area) {
  const Vec3 n = area.normalized();
  const Vec3 u = n.unitOrthogonal(), w = n.cross(u);
  const int m = static_cast<int>(loop.size());
  std::vector<Eigen::Vector2d> q(m);
  for (int k = 0; k < m; ++k) q[k] = {u.dot(position[loop[k]]), w.dot(position[loop[k]])};
  auto orient = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
    const Eigen::Vector2d x = b - a, y = c - a;
    return x.x() * y.y() - x.y() * y.x();
  };
  for (int i = 0; i < m; ++i)
    for (int j = i + 2; j < m; ++j) {
      if (i == 0 && j == m - 1) continue;
      const auto &a = q[i], &b = q[(i + 1) % m], &c = q[j], &d = q[(j + 1) % m];
      const double abc = orient(a, b, c), abd = orient(a, b, d), cda = orient(c, d, a), cdb = orient(c, d, b);
      if (abc == 0 && abd == 0) {  // collinear: do they overlap along the line?
        const Eigen::Vector2d t = b - a;
        const double s0 = t.dot(c - a), s1 = t.dot(d - a);
        if (std::max(s0, s1) >= 0 && std::min(s0, s1) <= t.squaredNorm()) return false;
      } else if (abc * abd <= 0 && cda * cdb <= 0) {
        return false;
      }
    }
  return true;
}

}  // namespace cvtmesh
