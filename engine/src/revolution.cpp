#include <algorithm>
#include <cmath>

#include "revolution.hpp"

namespace cvtmesh {

namespace {

// A face of a swept prism: its corners with consecutive repeats (a corner on
// the axis, met twice) removed.
std::vector<int> distinct_corners(std::initializer_list<int> corners) {
  std::vector<int> loop;
  for (int c : corners)
    if (loop.empty() || loop.back() != c) loop.push_back(c);
  if (loop.size() > 1 && loop.front() == loop.back()) loop.pop_back();
  return loop;
}

// Appends the triangles of a face: a quad is cut along the diagonal through
// its lowest-numbered corner, which its neighbour across it cuts alike.
void add_triangles(const std::vector<int>& loop, std::vector<std::array<int, 3>>& out) {
  if (loop.size() == 3) out.push_back({loop[0], loop[1], loop[2]});
  if (loop.size() != 4) return;
  const int low = static_cast<int>(std::min_element(loop.begin(), loop.end()) - loop.begin());
  const int a = loop[low], b = loop[(low + 1) % 4], c = loop[(low + 2) % 4], d = loop[(low + 3) % 4];
  out.push_back({a, b, c});
  out.push_back({a, c, d});
}

}  // namespace

Domain revolve(const Profile& profile, int segments, const std::string& name) {
  // Point ids: one per axis point, `segments` per other point (ring k at k).
  std::vector<int> first(profile.point.size());
  std::vector<Vec3> pts;
  for (std::size_t v = 0; v < profile.point.size(); ++v) {
    const double rho = profile.point[v].x(), z = profile.point[v].y();
    first[v] = static_cast<int>(pts.size());
    const int rings = rho == 0 ? 1 : segments;
    for (int k = 0; k < rings; ++k) {
      const double phi = 2 * M_PI * k / segments;
      pts.emplace_back(rho * std::cos(phi), rho * std::sin(phi), z);
    }
  }
  auto id = [&](int v, int k) { return profile.point[v].x() == 0 ? first[v] : first[v] + k % segments; };

  std::vector<std::array<int, 4>> tets;
  std::vector<std::array<int, 3>> faces;
  for (const auto& t : profile.triangle)
    for (int k = 0; k < segments; ++k) {
      const int a = id(t[0], k), b = id(t[1], k), c = id(t[2], k);
      const int a1 = id(t[0], k + 1), b1 = id(t[1], k + 1), c1 = id(t[2], k + 1);
      faces.clear();
      for (const auto& loop : {distinct_corners({a, b, c}), distinct_corners({a1, b1, c1}),
                               distinct_corners({a, b, b1, a1}), distinct_corners({b, c, c1, b1}),
                               distinct_corners({c, a, a1, c1})})
        add_triangles(loop, faces);
      // The prism is convex: it is the cone from its lowest corner over the faces that miss it.
      const int apex = std::min({a, b, c, a1, b1, c1});
      for (const auto& f : faces) {
        if (f[0] == apex || f[1] == apex || f[2] == apex) continue;
        std::array<int, 4> tet = {apex, f[0], f[1], f[2]};
        if (tet_volume(pts[tet[0]], pts[tet[1]], pts[tet[2]], pts[tet[3]]) < 0) std::swap(tet[2], tet[3]);
        tets.push_back(tet);
      }
    }
  return Domain(name, std::move(pts), std::move(tets));
}

}  // namespace cvtmesh
