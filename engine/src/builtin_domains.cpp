#include "cvtmesh/engine/builtin_domains.hpp"

#include <cmath>
#include <sstream>

#include "cvtmesh/engine/tetgen_adapter.hpp"

namespace cvtmesh {

namespace {

std::string switches_for(double volume, int tets) {
  std::ostringstream s;
  s.precision(6);
  s << "pq1.414a" << 2.0 * volume / tets;
  return s.str();
}

// Appends the two triangles of the quad (a, b, c, d).
void add_quad(Surface& s, int a, int b, int c, int d) {
  s.facet.push_back({a, b, c});
  s.facet.push_back({a, c, d});
}

}  // namespace

Domain make_box(const Box& box, int tets) {
  Surface s;
  for (int k = 0; k < 8; ++k)
    s.point.emplace_back(k & 1 ? box.hi.x() : box.lo.x(), k & 2 ? box.hi.y() : box.lo.y(),
                         k & 4 ? box.hi.z() : box.lo.z());
  s.facet = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  return tetrahedralize(s, switches_for(box.volume(), tets), "box");
}

Domain make_torus(double R, double r, int tets) {
  const int nu = 48, nv = 16;
  Surface s;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double u = 2 * M_PI * i / nu, v = 2 * M_PI * j / nv;
      s.point.emplace_back((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u),
                           r * std::sin(v));
    }
  auto id = [&](int i, int j) { return (i % nu) * nv + (j % nv); };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) add_quad(s, id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
  return tetrahedralize(s, switches_for(2 * M_PI * M_PI * R * r * r, tets), "torus");
}

Domain make_sphere_hole(double hole) {
  const int nphi = 40, ntheta = 20, nz = 12;
  const double theta0 = std::asin(hole), ztop = std::cos(theta0);
  Surface s;
  // Sphere rings from the top circle (theta0) to the bottom one (pi - theta0).
  for (int i = 0; i <= ntheta; ++i) {
    const double th = theta0 + (M_PI - 2 * theta0) * i / ntheta;
    for (int k = 0; k < nphi; ++k) {
      const double ph = 2 * M_PI * k / nphi;
      s.point.emplace_back(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
    }
  }
  auto sphere = [&](int i, int k) { return i * nphi + (k % nphi); };
  // Inner cylinder rings strictly between the two circles.
  const int first_cyl = static_cast<int>(s.point.size());
  for (int i = 1; i < nz; ++i) {
    const double z = ztop - 2 * ztop * i / nz;
    for (int k = 0; k < nphi; ++k) {
      const double ph = 2 * M_PI * k / nphi;
      s.point.emplace_back(hole * std::cos(ph), hole * std::sin(ph), z);
    }
  }
  auto cyl = [&](int i, int k) {
    if (i == 0) return sphere(0, k);
    if (i == nz) return sphere(ntheta, k);
    return first_cyl + (i - 1) * nphi + (k % nphi);
  };
  for (int i = 0; i < ntheta; ++i)
    for (int k = 0; k < nphi; ++k) add_quad(s, sphere(i, k), sphere(i + 1, k), sphere(i + 1, k + 1), sphere(i, k + 1));
  for (int i = 0; i < nz; ++i)
    for (int k = 0; k < nphi; ++k) add_quad(s, cyl(i, k), cyl(i, k + 1), cyl(i + 1, k + 1), cyl(i + 1, k));
  const double volume = 4.0 / 3.0 * M_PI - M_PI * hole * hole * 2 * ztop;
  return tetrahedralize(s, switches_for(volume, 6000), "sphere-hole");
}

Domain make_cube_grid(int n) {
  std::vector<Vec3> pts;
  auto id = [&](int i, int j, int k) { return (k * (n + 1) + j) * (n + 1) + i; };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) pts.emplace_back(double(i) / n, double(j) / n, double(k) / n);
  // Kuhn split along the main diagonal 0-7 (corner c = x + 2y + 4z): conforming across hexahedra.
  const int kuhn[6][4] = {{0, 1, 3, 7}, {0, 3, 2, 7}, {0, 2, 6, 7}, {0, 6, 4, 7}, {0, 4, 5, 7}, {0, 5, 1, 7}};
  std::vector<std::array<int, 4>> tets;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        int corner[8];
        for (int c = 0; c < 8; ++c) corner[c] = id(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
        for (const auto& t : kuhn) {
          std::array<int, 4> tet = {corner[t[0]], corner[t[1]], corner[t[2]], corner[t[3]]};
          if (tet_volume(pts[tet[0]], pts[tet[1]], pts[tet[2]], pts[tet[3]]) < 0) std::swap(tet[2], tet[3]);
          tets.push_back(tet);
        }
      }
  return Domain("cube" + std::to_string(n), std::move(pts), std::move(tets));
}

}  // namespace cvtmesh
