#include <catch2/catch.hpp>
#include <map>

#include "cvtmesh/engine/builtin_domains.hpp"
#include "cvtmesh/engine/error.hpp"
#include "cvtmesh/engine/subdomain.hpp"

using namespace cvtmesh;

TEST_CASE("the strata model: three layers between two non-planar horizons, tiling the box") {
  const Domain d = make_strata(3);
  CHECK(region_ids(d) == std::vector<int>{1, 2, 3});
  CHECK(d.volume() == Approx(4).epsilon(1e-12));
  CHECK(d.is_convex());  // as a whole, the box (meshed whole, it is clipped by its walls)
  std::map<int, double> volume;
  for (std::size_t t = 0; t < d.tets().size(); ++t) {
    const auto c = d.tet_corners(static_cast<int>(t));
    volume[d.tet_region()[t]] += tet_volume(c[0], c[1], c[2], c[3]);
  }
  // Each layer's volume: the integral of its thickness over [0,2]^2 (the
  // horizons are exact at the grid's nodes, within O(h^2) between them).
  // sin(pi x / 2 + 0.3) sin(pi y / 2) integrates to (4/pi)^2 cos(0.3), and
  // cos(pi (x - y) / 2) to |int_0^2 exp(i pi x / 2) dx|^2 = (4/pi)^2.
  const double s1 = 4 * 0.32 + 0.07 * (16 / (M_PI * M_PI)) * std::cos(0.3);
  const double s2 = 4 * 0.66 + 0.08 * (16 / (M_PI * M_PI));
  CHECK(volume[1] == Approx(s1).epsilon(0.02));
  CHECK(volume[2] == Approx(s2 - s1).epsilon(0.02));
  CHECK(volume[3] == Approx(4 - s2).epsilon(0.02));
  CHECK(volume[1] + volume[2] + volume[3] == Approx(4).epsilon(1e-12));
}

TEST_CASE("a region as a VOI of its own keeps the maps to the whole VOI and marks its interfaces") {
  const Domain whole = make_strata(3);
  double total = 0;
  int interface_faces = 0;
  for (int r : region_ids(whole)) {
    const SubDomain part = subdomain(whole, r);
    CHECK(part.region == r);
    CHECK_FALSE(part.domain.is_convex());
    total += part.domain.volume();
    REQUIRE(part.point.size() == part.domain.points().size());
    for (std::size_t v = 0; v < part.point.size(); ++v) CHECK(part.domain.points()[v] == whole.points()[part.point[v]]);
    for (std::size_t f = 0; f < part.face.size(); ++f) {
      std::array<int, 3> g;
      for (int k = 0; k < 3; ++k) g[k] = part.point[part.domain.faces()[f][k]];
      std::sort(g.begin(), g.end());
      CHECK(g == whole.faces()[part.face[f]]);
      // An interface face: on this region's boundary, inside the whole VOI.
      CHECK(static_cast<bool>(part.interface[f]) ==
            (part.domain.face_on_boundary(static_cast<int>(f)) && !whole.face_on_boundary(part.face[f])));
      interface_faces += part.interface[f];
    }
  }
  CHECK(total == Approx(whole.volume()).epsilon(1e-12));
  // Both horizons, 6 x 6 grid squares of two triangles each, seen from both sides.
  CHECK(interface_faces == 2 * 2 * 6 * 6 * 2);
}

TEST_CASE("a region that is not a closed manifold on its own is refused with its id") {
  // Two tetrahedra of region 4 that touch along an edge only (the first and
  // third of one grid cell: they share its diagonal), inside a region 0.
  const Domain grid = make_cube_grid(2);
  std::vector<int> region(grid.tets().size(), 0);
  region[0] = region[2] = 4;
  const Domain whole("two", grid.points(), grid.tets(), region);
  CHECK_THROWS_WITH(subdomain(whole, 4), Catch::Contains("region 4"));
}
