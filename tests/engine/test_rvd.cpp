#include <catch2/catch.hpp>
#include <algorithm>
#include <map>
#include <random>

#include "cvtmesh/engine/builtin_domains.hpp"
#include "cvtmesh/engine/field.hpp"
#include "cvtmesh/engine/rvd.hpp"
#include "cvtmesh/engine/sampling.hpp"
#include "cvtmesh/io/domain_io.hpp"

using namespace cvtmesh;

namespace {

double pieces_volume(const std::vector<ConvexCell>& pieces) {
  double v = 0;
  for (const auto& p : pieces) v += p.volume();
  return v;
}

// Area of the facet between i and k as seen from cell i.
std::map<std::pair<int, int>, double> facet_areas(const RestrictedDiagram& rvd) {
  std::map<std::pair<int, int>, double> area;
  std::vector<ConvexCell> pieces;
  for (int i = 0; i < rvd.size(); ++i) {
    rvd.cell(i, pieces);
    for (const auto& p : pieces)
      for (int f = 0; f < p.face_count(); ++f) {
        if (p.face_tag(f).kind() != PlaneKind::Bisector) continue;
        const int* l = p.face_begin(f);
        double a = 0;
        for (int k = 1; k + 1 < p.face_size(f); ++k)
          a += 0.5 * (p.vertex(l[k]) - p.vertex(l[0])).cross(p.vertex(l[k + 1]) - p.vertex(l[0])).norm();
        area[{i, static_cast<int>(p.face_tag(f).id())}] += a;
      }
  }
  return area;
}

void check_tiling(const Region& region, const std::vector<Vec3>& seeds) {
  const RestrictedDiagram rvd(region, seeds);
  double total = 0;
  std::vector<ConvexCell> pieces;
  for (int i = 0; i < rvd.size(); ++i) {
    rvd.cell(i, pieces);
    total += pieces_volume(pieces);
  }
  CHECK(total == Approx(region.volume()).epsilon(1e-9));
  // Every interior facet is seen from both of its cells, with the same area.
  const auto area = facet_areas(rvd);
  for (const auto& [key, a] : area) {
    if (a < 1e-14) continue;
    const auto other = area.find({key.second, key.first});
    REQUIRE(other != area.end());
    CHECK(other->second == Approx(a).epsilon(1e-9).margin(1e-14));
  }
}

}  // namespace

TEST_CASE("box cells match a brute-force clipping by every other seed") {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Vec3> seeds(200);
  for (auto& s : seeds) s = Vec3(u(rng), u(rng), u(rng));
  const Region box = Region::of_box(Box{});
  const RestrictedDiagram rvd(box, seeds);
  std::vector<ConvexCell> pieces;
  for (int i = 0; i < 200; i += 7) {
    ConvexCell brute = ConvexCell::box(Box{});
    for (int k = 0; k < 200; ++k)
      if (k != i) brute.clip(bisector(seeds[i], seeds[k]), PlaneTag::bisector(k));
    rvd.cell(i, pieces);
    CHECK(pieces_volume(pieces) == Approx(brute.volume()).epsilon(1e-12));
  }
}

TEST_CASE("restricted cells tile a box region, a convex VOI and the torus") {
  const Domain cube = make_cube_grid(6);
  const Field iso = make_field("iso", cube);
  SECTION("box") {
    Box b;
    b.hi = Vec3(2, 1, 0.5);
    check_tiling(Region::of_box(b), sample_seeds(b, iso, 300, 1));
  }
  SECTION("convex VOI") { check_tiling(Region::voi(cube), sample_seeds(cube, iso, 300, 2)); }
  SECTION("torus") {
    const Domain torus = load_domain("torus");
    check_tiling(Region::voi(torus), sample_seeds(torus, iso, 400, 3));
  }
  SECTION("sphere with a hole") {
    const Domain hole = load_domain("sphere-hole");
    check_tiling(Region::voi(hole), sample_seeds(hole, iso, 300, 4));
  }
}

TEST_CASE("seeds outside a non-convex VOI get empty or clipped cells") {
  const Domain torus = load_domain("torus");
  std::vector<Vec3> seeds = sample_seeds(torus, make_field("iso", torus), 100, 5);
  seeds.push_back(Vec3(0, 0, 0));  // in the hole of the torus
  check_tiling(Region::voi(torus), seeds);
}

namespace {

// Each cell read off the triangulation against the same cell cut from the
// region by its neighbours' bisectors (a diagram given neighbours only), to
// a relative `volume_tol`.
void check_read_cells(const Region& region, const std::vector<Vec3>& seeds, double volume_tol = 1e-12) {
  const RestrictedDiagram read(region, seeds), clipped(region, seeds, delaunay_neighbours(seeds));
  std::vector<ConvexCell> a, b;
  auto tags = [](const std::vector<ConvexCell>& pieces) {
    std::vector<std::int64_t> t;
    for (const auto& p : pieces)
      for (int f = 0; f < p.face_count(); ++f) t.push_back(p.face_tag(f).packed);
    std::sort(t.begin(), t.end());
    return t;
  };
  for (int i = 0; i < read.size(); ++i) {
    read.cell(i, a);
    clipped.cell(i, b);
    INFO("cell " << i);
    REQUIRE(a.size() == b.size());
    CHECK(pieces_volume(a) == Approx(pieces_volume(b)).epsilon(volume_tol).margin(1e-15));
    CHECK(tags(a) == tags(b));
    int va = 0, vb = 0;
    for (const auto& p : a) va += p.vertex_count();
    for (const auto& p : b) vb += p.vertex_count();
    CHECK(va == vb);
  }
}

int clipped_count(const std::vector<Vec3>& seeds) {
  const VoronoiVertices vv = voronoi_diagram(seeds).vertices;
  return static_cast<int>(std::count(vv.clip.begin(), vv.clip.end(), 1));
}

}  // namespace

TEST_CASE("cells read off the Delaunay triangulation are the cells clipped by every neighbour") {
  const Domain cube = make_cube_grid(6);
  const Field iso = make_field("iso", cube);
  SECTION("box") {
    Box b;
    b.hi = Vec3(2, 1, 0.5);
    const std::vector<Vec3> seeds = sample_seeds(b, iso, 2000, 7);
    CHECK(clipped_count(seeds) < 200);  // the seeds' convex hull only
    check_read_cells(Region::of_box(b), seeds);
  }
  SECTION("convex VOI") { check_read_cells(Region::voi(cube), sample_seeds(cube, iso, 1000, 8)); }
  SECTION("torus") {
    const Domain torus = load_domain("torus");
    check_read_cells(Region::voi(torus), sample_seeds(torus, iso, 1000, 9));
  }
  SECTION("a thin plate") {
    Box b;
    b.hi = Vec3(1, 1, 0.001);
    check_read_cells(Region::of_box(b), sample_seeds(b, iso, 400, 11));
  }
  SECTION("far from the origin") {
    Box b;
    b.lo = Vec3::Constant(1e6);
    b.hi = Vec3::Constant(1e6 + 1);
    // Clipping cancels about 1e6 / 0.1 of a cell's digits there (plane
    // offsets of 1e6 cells' widths); the circumcentres are relative to a corner.
    check_read_cells(Region::of_box(b), sample_seeds(b, iso, 500, 10), 1e-7);
  }
}

TEST_CASE("cospherical seeds are clipped, not read off the triangulation") {
  // The centres of a 6 x 6 x 6 grid: every eight neighbours lie on a sphere,
  // so each Voronoi vertex is the circumcentre of several tetrahedra.
  std::vector<Vec3> seeds;
  for (int x = 0; x < 6; ++x)
    for (int y = 0; y < 6; ++y)
      for (int z = 0; z < 6; ++z) seeds.emplace_back((x + 0.5) / 6, (y + 0.5) / 6, (z + 0.5) / 6);
  CHECK(clipped_count(seeds) == 216);
  check_tiling(Region::of_box(Box{}), seeds);
  // One seed moved off the lattice: the seeds around it stay clipped, the far ones too.
  seeds[100] += Vec3(0.01, 0.02, -0.015);
  CHECK(clipped_count(seeds) == 216);
  check_read_cells(Region::of_box(Box{}), seeds);
}
