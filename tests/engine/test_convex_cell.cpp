#include <catch2/catch.hpp>

#include "cvtmesh/engine/convex_cell.hpp"

using namespace cvtmesh;

TEST_CASE("a box has the volume of its sides' product") {
  Box b;
  b.lo = Vec3(-1, 0, 2);
  b.hi = Vec3(1, 3, 2.5);
  const ConvexCell c = ConvexCell::box(b);
  CHECK(c.face_count() == 6);
  CHECK(c.volume() == Approx(2 * 3 * 0.5));
}

TEST_CASE("clipping the unit cube by a plane keeps the right part") {
  ConvexCell c = ConvexCell::box(Box{});
  // x + y + z <= 1 leaves the corner tetrahedron of volume 1/6.
  CHECK(c.clip(Plane{Vec3(1, 1, 1), 1.0}, PlaneTag::bisector(7)) == ClipResult::Clipped);
  CHECK(c.volume() == Approx(1.0 / 6));
  CHECK(c.face_count() == 4);
  int cut_faces = 0;
  for (int f = 0; f < c.face_count(); ++f)
    if (c.face_tag(f) == PlaneTag::bisector(7)) ++cut_faces;
  CHECK(cut_faces == 1);
  // Outward orientation of every face: the loop's normal agrees with the plane.
  for (int f = 0; f < c.face_count(); ++f) {
    // Newell's normal: robust to the zero-length edges a cut through vertices leaves.
    const int* l = c.face_begin(f);
    Vec3 n = Vec3::Zero();
    for (int k = 0; k < c.face_size(f); ++k)
      n += c.vertex(l[k]).cross(c.vertex(l[(k + 1) % c.face_size(f)]));
    CHECK(n.dot(c.face_plane(f).n) > 0);
  }
}

TEST_CASE("clipping keeps or removes whole cells when the plane misses") {
  ConvexCell c = ConvexCell::box(Box{});
  CHECK(c.clip(Plane{Vec3(1, 0, 0), 2.0}, PlaneTag::bisector(1)) == ClipResult::Unchanged);
  CHECK(c.volume() == Approx(1.0));
  CHECK(c.clip(Plane{Vec3(1, 0, 0), -1.0}, PlaneTag::bisector(1)) == ClipResult::Vanished);
  CHECK(c.empty());
}

TEST_CASE("random cuts of a cube: volumes of the two sides add up") {
  for (int trial = 0; trial < 50; ++trial) {
    const Vec3 n = Vec3::Random();
    const Vec3 point = 0.5 * (Vec3::Random() + Vec3::Ones());
    const Plane pl{n, n.dot(point)};
    ConvexCell a = ConvexCell::box(Box{}), b = ConvexCell::box(Box{});
    a.clip(pl, PlaneTag::bisector(0));
    b.clip(Plane{-n, -n.dot(point)}, PlaneTag::bisector(1));
    CHECK(a.volume() + b.volume() == Approx(1.0).epsilon(1e-12));
  }
}

TEST_CASE("a tetrahedron clipped through its middle") {
  ConvexCell t = ConvexCell::tetrahedron({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)},
                                         {PlaneTag::tet_face(0), PlaneTag::tet_face(1),
                                          PlaneTag::tet_face(2), PlaneTag::tet_face(3)});
  CHECK(t.volume() == Approx(1.0 / 6));
  t.clip(Plane{Vec3(0, 0, 1), 0.5}, PlaneTag::bisector(3));
  // Removing the tip z > 1/2 (a tet scaled by 1/2) leaves 7/8 of the volume.
  CHECK(t.volume() == Approx(7.0 / 48));
}
