#include "cvtmesh/engine/builtin_domains.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "revolution.hpp"

namespace cvtmesh {

namespace {

// The box cut into n[0] x n[1] x n[2] cells, each split into six tetrahedra
// along its main diagonal (Kuhn's subdivision: conforming across cells).
Domain make_grid(const Box& box, const std::array<int, 3>& n, const std::string& name) {
  const Vec3 side = box.hi - box.lo;
  std::vector<Vec3> pts;
  auto id = [&](int i, int j, int k) { return (k * (n[1] + 1) + j) * (n[0] + 1) + i; };
  for (int k = 0; k <= n[2]; ++k)
    for (int j = 0; j <= n[1]; ++j)
      for (int i = 0; i <= n[0]; ++i)
        pts.push_back(box.lo + Vec3(side.x() * i / n[0], side.y() * j / n[1], side.z() * k / n[2]));
  // Corner c of a cell is x + 2y + 4z; the six tetrahedra share the diagonal 0-7.
  const int kuhn[6][4] = {{0, 1, 3, 7}, {0, 3, 2, 7}, {0, 2, 6, 7}, {0, 6, 4, 7}, {0, 4, 5, 7}, {0, 5, 1, 7}};
  std::vector<std::array<int, 4>> tets;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        int corner[8];
        for (int c = 0; c < 8; ++c) corner[c] = id(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
        for (const auto& t : kuhn) {
          std::array<int, 4> tet = {corner[t[0]], corner[t[1]], corner[t[2]], corner[t[3]]};
          if (tet_volume(pts[tet[0]], pts[tet[1]], pts[tet[2]], pts[tet[3]]) < 0) std::swap(tet[2], tet[3]);
          tets.push_back(tet);
        }
      }
  return Domain(name, std::move(pts), std::move(tets));
}

// Cells per side for about `tets` tetrahedra in nearly cubic cells. A side
// thinner than the cell gets one layer: a quality mesher would need
// tetrahedra as small as the thinnest side, millions for a thin plate.
std::array<int, 3> cells_for(const Vec3& side, int tets) {
  std::array<int, 3> n{1, 1, 1};
  std::array<bool, 3> thin{false, false, false};
  for (int pass = 0; pass < 3; ++pass) {
    double volume = 1, cells = std::max(1.0, tets / 6.0);
    int free = 0;
    for (int a = 0; a < 3; ++a)
      if (!thin[a]) volume *= side[a], ++free;
    if (free == 0) break;
    const double h = std::pow(volume / cells, 1.0 / free);
    bool changed = false;
    for (int a = 0; a < 3; ++a)
      if (!thin[a] && side[a] < h) thin[a] = changed = true;
    if (!changed) {
      for (int a = 0; a < 3; ++a)
        if (!thin[a]) n[a] = std::max(1, static_cast<int>(std::lround(side[a] / h)));
      break;
    }
  }
  return n;
}

// Edge bound of a profile swept in `segments` turns into about `tets`
// tetrahedra (three per swept triangle, equilateral ones of that edge).
double profile_edge(double area, int segments, int tets) {
  const double triangles = std::max(1.0, tets / (3.0 * segments));
  return std::sqrt(4 * area / (std::sqrt(3.0) * triangles));
}

}  // namespace

Domain make_torus(double R, double r, int tets) {
  const int nu = 48, nv = 16;
  std::vector<Eigen::Vector2d> loop;
  for (int j = 0; j < nv; ++j) {
    const double v = 2 * M_PI * j / nv;
    loop.emplace_back(R + r * std::cos(v), r * std::sin(v));
  }
  return revolve(mesh_profile(loop, profile_edge(M_PI * r * r, nu, tets)), nu, "torus");
}

Domain make_sphere_hole(double hole) {
  const int nphi = 40, ntheta = 20, nz = 12;
  const double theta0 = std::asin(hole), ztop = std::cos(theta0);
  // The sphere's arc from the top circle (theta0) to the bottom one (pi -
  // theta0), then the hole's wall back up.
  std::vector<Eigen::Vector2d> loop;
  for (int i = 0; i <= ntheta; ++i) {
    const double th = theta0 + (M_PI - 2 * theta0) * i / ntheta;
    loop.emplace_back(std::sin(th), std::cos(th));
  }
  for (int i = nz - 1; i >= 1; --i) loop.emplace_back(hole, ztop - 2 * ztop * i / nz);
  const double area = M_PI / 2 - theta0 - hole * ztop;  // of the profile
  return revolve(mesh_profile(loop, profile_edge(area, nphi, 6000)), nphi, "sphere-hole");
}

Domain make_sphere(double radius, int tets) {
  const int nphi = 40, ntheta = 20;
  // The meridian from pole to pole; the axis closes the profile.
  std::vector<Eigen::Vector2d> loop;
  for (int i = 0; i <= ntheta; ++i) {
    const double th = M_PI * i / ntheta;
    loop.emplace_back(i == 0 || i == ntheta ? 0.0 : radius * std::sin(th), radius * std::cos(th));
  }
  return revolve(mesh_profile(loop, profile_edge(M_PI * radius * radius / 2, nphi, tets)), nphi, "sphere");
}

Domain make_box(const Box& box, int tets) {
  return make_grid(box, cells_for(box.hi - box.lo, tets), "box");
}

// Horizons of the strata model: smooth, non-planar, apart everywhere
// (s1 in [0.25, 0.39], s2 in [0.58, 0.74]).
double lower_horizon(double x, double y) { return 0.32 + 0.07 * std::sin(M_PI * x / 2 + 0.3) * std::sin(M_PI * y / 2); }
double upper_horizon(double x, double y) { return 0.66 + 0.08 * std::cos(M_PI * (x - y) / 2); }

Domain make_strata(int cells) {
  // The grid's thirds in z are mapped onto the layers between the horizons,
  // linearly in z over each column: each layer is a whole number of cells
  // thick, and every interface is made of the grid's faces.
  const int layer = std::max(1, cells / 3), n_xy = std::max(2, 2 * cells);
  const Domain grid = make_grid(Box{Vec3(0, 0, 0), Vec3(2, 2, 1)}, {n_xy, n_xy, 3 * layer}, "strata");
  std::vector<Vec3> pts = grid.points();
  for (Vec3& q : pts) {
    const double s1 = lower_horizon(q.x(), q.y()), s2 = upper_horizon(q.x(), q.y()), t = q.z() * 3;
    q.z() = t <= 1 ? t * s1 : t <= 2 ? s1 + (t - 1) * (s2 - s1) : s2 + (t - 2) * (1 - s2);
  }
  std::vector<int> region;
  for (int t = 0; t < static_cast<int>(grid.tets().size()); ++t) {
    const auto c = grid.tet_corners(t);
    region.push_back(1 + static_cast<int>(std::floor((c[0] + c[1] + c[2] + c[3]).z() / 4 * 3)));
  }
  return Domain("strata", std::move(pts), grid.tets(), std::move(region));
}

Domain make_cube_grid(int n) { return make_grid(Box{Vec3(0, 0, 0), Vec3(1, 1, 1)}, {n, n, n}, "cube" + std::to_string(n)); }

}  // namespace cvtmesh
