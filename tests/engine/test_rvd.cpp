#include <catch2/catch.hpp>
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
