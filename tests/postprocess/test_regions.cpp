#include <catch2/catch.hpp>
#include <map>
#include <random>

#include "cvtmesh/engine/builtin_domains.hpp"
#include "cvtmesh/engine/field.hpp"
#include "cvtmesh/engine/sampling.hpp"
#include "cvtmesh/engine/subdomain.hpp"
#include "cvtmesh/postprocess/build_mesh.hpp"
#include "cvtmesh/postprocess/cell_geometry.hpp"
#include "cvtmesh/postprocess/mesh_check.hpp"

using namespace cvtmesh;

namespace {

// A tetrahedral VOI with regions given by where each tetrahedron's centroid lies.
Domain with_regions(const Domain& d, const std::function<int(const Vec3&)>& region_at) {
  std::vector<int> region;
  for (std::size_t t = 0; t < d.tets().size(); ++t) {
    const auto c = d.tet_corners(static_cast<int>(t));
    region.push_back(region_at((c[0] + c[1] + c[2] + c[3]) / 4));
  }
  return Domain(d.source(), d.points(), d.tets(), region);
}

struct Meshed {
  PolyMesh mesh;
  MeshCheck check;
  std::vector<int> part;
};

Meshed mesh_by_region(const Domain& whole, const std::vector<int>& seeds_per_region, std::uint64_t rng) {
  std::vector<SubDomain> parts;
  for (int r : region_ids(whole)) parts.push_back(subdomain(whole, r));
  std::vector<Vec3> seeds;
  Meshed out;
  for (std::size_t r = 0; r < parts.size(); ++r) {
    const Field iso = make_field("iso", parts[r].domain);
    for (const Vec3& x : sample_seeds(parts[r].domain, iso, seeds_per_region[r], rng + r))
      seeds.push_back(x), out.part.push_back(static_cast<int>(r));
  }
  out.mesh = build_mesh_by_region(parts, seeds, out.part);
  out.check = check_mesh(out.mesh, whole.volume());
  for (const auto& p : out.check.problems) UNSCOPED_INFO(p);
  return out;
}

// Every face between two regions lies on the interface; no cell crosses it.
void check_regions(const Meshed& m, const Domain& whole) {
  CHECK(m.check.valid);
  CHECK(m.check.open_cells == 0);
  CHECK(m.check.total_volume == Approx(whole.volume()).epsilon(1e-9));
  const auto ids = region_ids(whole);
  std::map<int, double> volume_of;
  for (int c = 0; c < m.mesh.cell_count(); ++c) volume_of[m.mesh.cell_region[c]] += m.check.cell_volume[c];
  for (int r : ids) {
    double v = 0;
    for (std::size_t t = 0; t < whole.tets().size(); ++t)
      if (whole.tet_region()[t] == r) {
        const auto c = whole.tet_corners(static_cast<int>(t));
        v += tet_volume(c[0], c[1], c[2], c[3]);
      }
    CHECK(volume_of[r] == Approx(v).epsilon(1e-9));  // each region tiled by its own cells
  }
}

}  // namespace

TEST_CASE("a box in two regions meshed region by region is conforming across the flat interface") {
  const Domain whole = with_regions(make_box(Box{Vec3(0, 0, 0), Vec3(2, 1, 1)}, 1500),
                                    [](const Vec3& c) { return c.x() < 1 ? 1 : 2; });
  const Meshed m = mesh_by_region(whole, {150, 400}, 5);
  check_regions(m, whole);
  int between = 0;
  std::map<std::pair<int, int>, int> faces_of;
  for (int f = 0; f < m.mesh.face_count(); ++f) {
    if (m.mesh.neighbour[f] < 0) continue;
    const int a = m.mesh.cell_region[m.mesh.owner[f]], b = m.mesh.cell_region[m.mesh.neighbour[f]];
    if (a == b) continue;
    ++between;
    for (int k = 0; k < m.mesh.face_size(f); ++k) CHECK(m.mesh.points[m.mesh.face_begin(f)[k]].x() == Approx(1).margin(1e-12));
    ++faces_of[{m.mesh.owner[f], m.mesh.neighbour[f]}];
  }
  CHECK(between > 30);
  // The interface is flat: the pieces of two cells on its triangles are one face.
  for (const auto& [pair, n] : faces_of) CHECK(n == 1);
}
TEST_CASE("three regions meeting along a line, and a faceted curved interface, are conforming") {
  SECTION("three regions of the unit cube grid") {
    const Domain whole = with_regions(make_cube_grid(6), [](const Vec3& c) {
      return c.x() < 0.5 ? 0 : c.y() < 0.5 ? 1 : 2;
    });
    check_regions(mesh_by_region(whole, {300, 120, 200}, 7), whole);
  }
  SECTION("a ball of tetrahedra inside the torus's neighbour, the box") {
    const Domain whole = with_regions(make_box(Box{Vec3(0, 0, 0), Vec3(1, 1, 1)}, 6000), [](const Vec3& c) {
      return (c - Vec3(0.45, 0.5, 0.55)).norm() < 0.3 ? 3 : 1;
    });
    check_regions(mesh_by_region(whole, {200, 500}, 9), whole);
  }
  SECTION("the torus cut in two by a plane through its axis") {
    const Domain whole = with_regions(make_torus(1, 0.4, 4000), [](const Vec3& c) { return c.x() + 0.3 * c.y() < 0 ? 1 : 2; });
    check_regions(mesh_by_region(whole, {400, 300}, 11), whole);
  }
}

namespace {
// The area of the triangles between regions a and b of the whole VOI.
double interface_area(const Domain& whole, int a, int b) {
  std::map<int, std::vector<int>> tets_of_face;
  for (std::size_t t = 0; t < whole.tets().size(); ++t)
    for (int f : whole.tet_faces(static_cast<int>(t))) tets_of_face[f].push_back(static_cast<int>(t));
  double area = 0;
  for (const auto& [f, tets] : tets_of_face) {
    if (tets.size() != 2) continue;
    const int ra = whole.tet_region()[tets[0]], rb = whole.tet_region()[tets[1]];
    if (std::minmax(ra, rb) != std::minmax(a, b)) continue;
    const auto& v = whole.faces()[f];
    const auto& p = whole.points();
    area += 0.5 * (p[v[1]] - p[v[0]]).cross(p[v[2]] - p[v[0]]).norm();
  }
  return area;
}
}  // namespace

TEST_CASE("the faces between two strata cover their interface once, owned by the lower region's cells") {
  const Domain whole = make_strata(3);
  const Meshed m = mesh_by_region(whole, {120, 90, 150}, 13);
  check_regions(m, whole);
  std::map<std::pair<int, int>, double> area;
  for (int f = 0; f < m.mesh.face_count(); ++f) {
    if (m.mesh.neighbour[f] < 0) continue;
    const int a = m.mesh.cell_region[m.mesh.owner[f]], b = m.mesh.cell_region[m.mesh.neighbour[f]];
    if (a == b) continue;
    CHECK(a < b);
    area[{a, b}] += loop_area(m.mesh.points, m.mesh.face_begin(f), m.mesh.face_size(f)).norm();
  }
  CHECK(area.size() == 2);  // the strata meet only at the two horizons
  CHECK(area[{1, 2}] == Approx(interface_area(whole, 1, 2)).epsilon(1e-9));
  CHECK(area[{2, 3}] == Approx(interface_area(whole, 2, 3)).epsilon(1e-9));
}

TEST_CASE("region by region with skewed interface faces merged, and with a single seed in a region") {
  const Domain whole = make_strata(3);
  std::vector<SubDomain> parts;
  for (int r : region_ids(whole)) parts.push_back(subdomain(whole, r));
  SECTION("merged as for OpenFOAM: still closed cells tiling the VOI; a face between two cells spans a bend") {
    std::vector<Vec3> seeds;
    std::vector<int> part;
    for (std::size_t r = 0; r < parts.size(); ++r)
      for (const Vec3& x : sample_seeds(parts[r].domain, make_field("iso", whole), 200, 17 + r))
        seeds.push_back(x), part.push_back(static_cast<int>(r));
    BoundaryMerge merge;
    merge.max_skewness = BoundaryMerge::openfoam_skewness;
    const PolyMesh mesh = build_mesh_by_region(parts, seeds, part, merge);
    const MeshCheck check = check_mesh(mesh, whole.volume());
    for (const auto& p : check.problems) UNSCOPED_INFO(p);
    CHECK(check.valid);
    CHECK(mesh.merged_interface_faces > 0);
  }
  SECTION("one seed in the middle stratum: one cell fills it") {
    std::vector<Vec3> seeds = sample_seeds(parts[0].domain, make_field("iso", whole), 50, 3);
    std::vector<int> part(seeds.size(), 0);
    seeds.push_back(Vec3(1, 1, 0.5)), part.push_back(1);
    for (const Vec3& x : sample_seeds(parts[2].domain, make_field("iso", whole), 40, 4)) seeds.push_back(x), part.push_back(2);
    const PolyMesh mesh = build_mesh_by_region(parts, seeds, part);
    const MeshCheck check = check_mesh(mesh, whole.volume());
    for (const auto& p : check.problems) UNSCOPED_INFO(p);
    CHECK(check.valid);
    const int middle = static_cast<int>(std::count(mesh.cell_region.begin(), mesh.cell_region.end(), 2));
    CHECK(middle == 1);
    CHECK(check.cell_volume[50] == Approx(parts[1].domain.volume()).epsilon(1e-9));
  }
}
