// The dual cell's cuts against ConvexCell::clip, the reference, on the same
// planes: the same outcome, volume, faces and radius after every cut.
#include <catch2/catch.hpp>
#include <algorithm>
#include <random>

#include "dual_cell.hpp"

using namespace cvtmesh;

namespace {

double face_area(const ConvexCell& c, int f) {
  const int* l = c.face_begin(f);
  Vec3 a = Vec3::Zero();
  for (int k = 1; k + 1 < c.face_size(f); ++k) a += (c.vertex(l[k]) - c.vertex(l[0])).cross(c.vertex(l[k + 1]) - c.vertex(l[0]));
  return 0.5 * a.norm();
}

// The faces of positive area (a dual cell keeps a face that rounding shrank
// to a point where ConvexCell::clip drops it).
std::vector<std::int64_t> area_tags(const ConvexCell& c, double floor) {
  std::vector<std::int64_t> t;
  for (int f = 0; f < c.face_count(); ++f)
    if (face_area(c, f) > floor) t.push_back(c.face_tag(f).packed);
  std::sort(t.begin(), t.end());
  return t;
}

void check_same(const DualCell& dual, const ConvexCell& ref, const Vec3& x) {
  ConvexCell got;
  dual.to_convex_cell(got);
  REQUIRE(got.empty() == ref.empty());
  if (ref.empty()) return;
  CHECK(got.volume() == Approx(ref.volume()).epsilon(1e-12));
  CHECK(area_tags(got, 1e-20) == area_tags(ref, 1e-20));
  double r2 = 0;
  for (int v = 0; v < ref.vertex_count(); ++v) r2 = std::max(r2, (ref.vertex(v) - x).squaredNorm());
  CHECK(dual.radius2(x) == Approx(r2).epsilon(1e-12));
  // Every face's loop is counter-clockwise seen from outside.
  for (int f = 0; f < got.face_count(); ++f) {
    const int* l = got.face_begin(f);
    Vec3 a = Vec3::Zero();
    for (int k = 1; k + 1 < got.face_size(f); ++k)
      a += (got.vertex(l[k]) - got.vertex(l[0])).cross(got.vertex(l[k + 1]) - got.vertex(l[0]));
    CHECK(a.dot(got.face_plane(f).n) >= -1e-14);
  }
}

}  // namespace

TEST_CASE("a dual cell cut by bisectors of random seeds is the clipped ConvexCell") {
  std::mt19937_64 rng(41);
  std::uniform_real_distribution<double> u(0, 1);
  const ConvexCell box = ConvexCell::box(Box{});
  DualCell start;
  REQUIRE(start.build(box));
  DualCell dual;
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 x(u(rng), u(rng), u(rng));
    dual.assign(start);
    ConvexCell ref = box;
    for (int k = 0; k < 40; ++k) {
      const Vec3 y = x + 0.4 * Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
      const Plane p = bisector(x, y);
      const ClipResult a = dual.clip(p, PlaneTag::bisector(k)), b = ref.clip(p, PlaneTag::bisector(k));
      REQUIRE(!dual.failed());
      REQUIRE(a == b);
      check_same(dual, ref, x);
      if (b == ClipResult::Vanished) break;
    }
  }
}

TEST_CASE("a dual cell cut through its own vertices and edges (a lattice's planes)") {
  // The bisectors of a seed at a lattice point against its 26 neighbours
  // pass through each other's vertices: cuts on the tolerance.
  const Vec3 x(0.5, 0.5, 0.5);
  const ConvexCell box = ConvexCell::box(Box{});
  DualCell dual;
  REQUIRE(dual.build(box));
  ConvexCell ref = box;
  int k = 0;
  for (int a = -1; a <= 1; ++a)
    for (int b = -1; b <= 1; ++b)
      for (int c = -1; c <= 1; ++c) {
        if (a == 0 && b == 0 && c == 0) continue;
        const Plane p = bisector(x, x + 0.2 * Vec3(a, b, c));
        const ClipResult r = dual.clip(p, PlaneTag::bisector(k)), s = ref.clip(p, PlaneTag::bisector(k));
        ++k;
        if (dual.failed()) {
          WARN("the dual cell gave up at cut " << k << " (its cells are then clipped as ConvexCells)");
          return;
        }
        CHECK(r == s);
        ConvexCell got;
        dual.to_convex_cell(got);
        CHECK(got.volume() == Approx(ref.volume()).epsilon(1e-12));
      }
  ConvexCell got;
  dual.to_convex_cell(got);
  // The cube of side 0.2: the edge and corner neighbours' bisectors only touch it.
  CHECK(got.volume() == Approx(0.2 * 0.2 * 0.2).epsilon(1e-12));
}

TEST_CASE("a dual cell is built only from a polytope whose vertices are simple") {
  DualCell dual;
  CHECK(dual.build(ConvexCell::box(Box{})));
  CHECK(dual.build(ConvexCell::tetrahedron({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)},
                                           {PlaneTag::wall(0), PlaneTag::wall(1), PlaneTag::wall(2), PlaneTag::wall(3)})));
  // A square pyramid's apex is on four faces.
  ConvexCell pyramid = ConvexCell::box(Box{});
  pyramid.clip(Plane{Vec3(1, 0, 1), 1.5}, PlaneTag::wall(6));
  pyramid.clip(Plane{Vec3(-1, 0, 1), 0.5}, PlaneTag::wall(7));
  pyramid.clip(Plane{Vec3(0, 1, 1), 1.5}, PlaneTag::wall(8));
  pyramid.clip(Plane{Vec3(0, -1, 1), 0.5}, PlaneTag::wall(9));
  CHECK_FALSE(dual.build(pyramid));
  CHECK_FALSE(dual.build(ConvexCell()));
}
