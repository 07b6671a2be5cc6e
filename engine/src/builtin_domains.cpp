#include "cvtmesh/engine/builtin_domains.hpp"

#include <algorithm>
#include <array>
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

}  // namespace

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

Domain make_sphere(double radius, int tets) {
  const int nphi = 40, ntheta = 20;
  Surface s;
  s.point.emplace_back(0, 0, radius);
  for (int i = 1; i < ntheta; ++i) {
    const double th = M_PI * i / ntheta;
    for (int k = 0; k < nphi; ++k) {
      const double ph = 2 * M_PI * k / nphi;
      s.point.emplace_back(radius * std::sin(th) * std::cos(ph), radius * std::sin(th) * std::sin(ph),
                           radius * std::cos(th));
    }
  }
  const int south = static_cast<int>(s.point.size());
  s.point.emplace_back(0, 0, -radius);
  auto ring = [&](int i, int k) { return 1 + (i - 1) * nphi + (k % nphi); };
  for (int k = 0; k < nphi; ++k) {
    s.facet.push_back({0, ring(1, k), ring(1, k + 1)});
    s.facet.push_back({south, ring(ntheta - 1, k + 1), ring(ntheta - 1, k)});
  }
  for (int i = 1; i + 1 < ntheta; ++i)
    for (int k = 0; k < nphi; ++k) add_quad(s, ring(i, k), ring(i + 1, k), ring(i + 1, k + 1), ring(i, k + 1));
  return tetrahedralize(s, switches_for(4.0 / 3.0 * M_PI * radius * radius * radius, tets), "sphere");
}

Domain make_box(const Box& box, int tets) {
  return make_grid(box, cells_for(box.hi - box.lo, tets), "box");
}

Domain make_cube_grid(int n) { return make_grid(Box{Vec3(0, 0, 0), Vec3(1, 1, 1)}, {n, n, n}, "cube" + std::to_string(n)); }

}  // namespace cvtmesh
