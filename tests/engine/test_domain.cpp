#include <catch2/catch.hpp>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <vector>

#include "cvtmesh/engine/builtin_domains.hpp"
#include "cvtmesh/engine/error.hpp"
#include "cvtmesh/io/domain_io.hpp"
#include "support/files.hpp"
#include "support/tools.hpp"

using namespace cvtmesh;
using Catch::Matchers::Contains;

using test::scratch;
using test::write_file;

namespace {
const std::vector<Vec3> kUnitTet = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
}  // namespace

TEST_CASE("cube20 is the unit cube split into 48000 tetrahedra, convex") {
  const Domain d = make_cube_grid(20);
  CHECK(d.tets().size() == 48000);
  CHECK(d.volume() == Approx(1.0).epsilon(1e-12));
  CHECK(d.boundary_triangles().size() == 6 * 20 * 20 * 2);
  REQUIRE(d.is_convex());
  CHECK(d.walls().size() == 6);
  CHECK(d.hull().volume() == Approx(1.0).epsilon(1e-12));
}

TEST_CASE("a box is a grid of nearly cubic cells, with one layer across a thin side") {
  const Domain box = load_domain("box:0,0,0,2,1,1");
  CHECK(box.volume() == Approx(2.0).epsilon(1e-12));
  CHECK(box.is_convex());
  CHECK(box.walls().size() == 6);
  CHECK(box.tets().size() > 2000);
  CHECK(box.tets().size() < 4000);
  // 1 x 1 x 0.001: TetGen's quality mesh of it took over a minute and 1.3 GB.
  const Domain plate = load_domain("box:0,0,0,1,1,0.001");
  CHECK(plate.volume() == Approx(1e-3).epsilon(1e-12));
  REQUIRE(plate.is_convex());
  CHECK(plate.walls().size() == 6);
  CHECK(plate.tets().size() < 4000);
  int spanning = 0;  // tetrahedra from the bottom to the top face: all of them, in one layer
  for (const auto& t : plate.tets()) {
    double zmin = 1, zmax = 0;
    for (int v : t) zmin = std::min(zmin, plate.points()[v].z()), zmax = std::max(zmax, plate.points()[v].z());
    spanning += zmin == 0 && zmax == 1e-3;
  }
  CHECK(spanning == static_cast<int>(plate.tets().size()));
}

namespace {

// The volume of the polygon `loop` of the (rho, z) half-plane swept about z
// through n chord-wedges: each turn's wedge has volume sin(2 pi / n) times
// the integral of rho over the polygon (Green's formula), whatever the
// tetrahedra that fill it.
double swept_volume(const std::vector<std::array<double, 2>>& loop, int n) {
  double rho_area = 0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const auto& p = loop[i];
    const auto& q = loop[(i + 1) % loop.size()];
    rho_area += (p[0] + q[0]) * (p[0] * q[1] - q[0] * p[1]) / 6;
  }
  return n * std::sin(2 * M_PI / n) * std::abs(rho_area);
}

// Tetrahedra that meet at a point of the VOI's boundary (the largest count).
std::size_t most_tets_at_a_point(const Domain& d) {
  std::vector<std::size_t> at(d.points().size(), 0);
  for (const auto& t : d.tets())
    for (int v : t) ++at[v];
  return *std::max_element(at.begin(), at.end());
}

}  // namespace

TEST_CASE("built-in volumes of revolution have the volume of their polyhedral surface, without TetGen") {
  std::vector<std::array<double, 2>> torus_loop;  // 16 points on the circle of radius 0.4 about rho = 1
  for (int j = 0; j < 16; ++j) torus_loop.push_back({1 + 0.4 * std::cos(2 * M_PI * j / 16), 0.4 * std::sin(2 * M_PI * j / 16)});
  const Domain torus = load_domain("torus");
  CHECK(torus.volume() == Approx(swept_volume(torus_loop, 48)).epsilon(1e-12));
  CHECK(torus.volume() == Approx(2 * M_PI * M_PI * 0.16).epsilon(0.03));
  CHECK_FALSE(torus.is_convex());
  CHECK(torus.tets().size() > 2000);
  CHECK(torus.tets().size() < 8000);
  // More tetrahedra on request, the same volume.
  const Domain fine = make_torus(1, 0.4, 20000);
  CHECK(fine.tets().size() > 3 * torus.tets().size());
  CHECK(fine.volume() == Approx(torus.volume()).epsilon(1e-12));

  const double hole = 0.3, theta0 = std::asin(hole), ztop = std::cos(theta0);
  std::vector<std::array<double, 2>> hole_loop;  // 21 points on the sphere, 11 on the wall
  for (int i = 0; i <= 20; ++i) {
    const double th = theta0 + (M_PI - 2 * theta0) * i / 20;
    hole_loop.push_back({std::sin(th), std::cos(th)});
  }
  for (int i = 11; i >= 1; --i) hole_loop.push_back({hole, ztop - 2 * ztop * i / 12});
  const Domain drilled = load_domain("sphere-hole");
  CHECK(drilled.volume() == Approx(swept_volume(hole_loop, 40)).epsilon(1e-12));
  CHECK_FALSE(drilled.is_convex());

  std::vector<std::array<double, 2>> meridian;  // pole to pole, closed by the axis
  for (int i = 0; i <= 20; ++i) meridian.push_back({i % 20 == 0 ? 0.0 : std::sin(M_PI * i / 20), std::cos(M_PI * i / 20)});
  const Domain ball = load_domain("sphere");
  CHECK(ball.volume() == Approx(swept_volume(meridian, 40)).epsilon(1e-12));
  // Points on the axis are shared by every turn; the interior ones are met
  // by a few dozen tetrahedra, not by all the sweep's.
  CHECK(most_tets_at_a_point(ball) < ball.tets().size() / 10);
}

TEST_CASE("inverted and degenerate tetrahedra are rejected, naming the element") {
  std::vector<Vec3> p = kUnitTet;
  CHECK_THROWS_WITH(Domain("t", p, {{0, 2, 1, 3}}), Contains("tetrahedron 1 is inverted"));
  p[3] = Vec3(1, 1, 0);
  CHECK_THROWS_WITH(Domain("t", p, {{0, 1, 2, 3}}), Contains("degenerate"));
  CHECK_THROWS_WITH(Domain("t", kUnitTet, {{0, 1, 2, 9}}), Contains("out of range"));
}

TEST_CASE("a non-manifold boundary is rejected") {
  // Two tetrahedra touching along one edge only.
  std::vector<Vec3> p = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1),
                         Vec3(0, -1, 0), Vec3(0, 0, -1)};
  CHECK_THROWS_WITH(Domain("t", p, {{0, 1, 2, 3}, {0, 1, 4, 5}}), Contains("closed manifold"));
}

TEST_CASE("TetGen .node/.ele files are read; malformed ones name the line") {
  write_file("a.node", "4 3 0 0\n0 0 0 0\n1 1 0 0\n2 0 1 0\n3 0 0 1\n");
  write_file("a.ele", "1 4 1\n0 0 1 2 3 7\n");
  const Domain d = read_tetgen(scratch("a.node"));
  CHECK(d.volume() == Approx(1.0 / 6));
  CHECK(d.tet_region()[0] == 7);
  write_file("b.node", "4 3 0 0\n0 0 0 0\n1 1 0 0\n2 0 x 0\n3 0 0 1\n");
  write_file("b.ele", "1 4 0\n0 0 1 2 3\n");
  CHECK_THROWS_WITH(read_tetgen(scratch("b.node")), Contains("b.node:4: expected a coordinate"));
  write_file("c.node", "4 3 0 0\n0 0 0 0\n1 1 0 0\n");
  CHECK_THROWS_WITH(read_tetgen(scratch("c.node")), Contains("the file ended"));
  write_file("d.node", "");
  CHECK_THROWS_WITH(read_tetgen(scratch("d.node")), Contains("empty"));
  CHECK_THROWS_WITH(read_tetgen(scratch("no_such.node")), Contains("cannot open"));
  write_file("e.node", "4 3 0 0\n0 0 0 0\n1 1 0 0\n2 0 1 0\n3 0 0 1\n");
  write_file("e.ele", "1 4 0\n0 0 1 2 8\n");
  CHECK_THROWS_WITH(read_tetgen(scratch("e.ele")), Contains("e.ele:2: point index 8 is out of range"));
  // A header announcing far more than the file holds is refused before anything
  // is allocated for it (the fuzzer's input: 2 GB asked for by a 58-byte file).
  write_file("f.node", "94913214 3 0 0\n0 0 0 1\n1 0 0 0\n12 0 1 1\n3 0 1 0\n4 1 0 1\n5 ");
  CHECK_THROWS_WITH(read_tetgen(scratch("f.node")),
                    Contains("f.node:1: the number of points 94913214 is more than the file holds"));
  write_file("g.node", "4 3 0 0\n0 0 0 0\n1 1 0 0\n2 0 1 0\n3 0 0 1\n");
  write_file("g.ele", "99999999 4 0\n0 0 1 2 3\n");
  CHECK_THROWS_WITH(read_tetgen(scratch("g.ele")),
                    Contains("g.ele:1: the number of tetrahedra 99999999 is more than the file holds"));
}

TEST_CASE("Medit .mesh files are read; malformed ones name the line") {
  const std::string ok = write_file("a.mesh",
                                    "MeshVersionFormatted 1\nDimension 3\nVertices\n4\n0 0 0 1\n1 0 0 1\n"
                                    "0 1 0 1\n0 0 1 1\nTetrahedra\n1\n1 2 3 4 5\nEnd\n");
  const Domain d = read_medit(ok);
  CHECK(d.volume() == Approx(1.0 / 6));
  CHECK(d.tet_region()[0] == 5);
  const std::string bad = write_file("b.mesh",
                                     "MeshVersionFormatted 1\nDimension 3\nVertices\n4\n0 0 0 1\n1 0 0 1\n"
                                     "0 1 0 1\n0 0 1 1\nTetrahedra\n1\n1 2 3 9 5\nEnd\n");
  CHECK_THROWS_WITH(read_medit(bad), Contains("b.mesh:11: vertex index 9 is out of range"));
  const std::string huge = write_file("d.mesh", "MeshVersionFormatted 1\nDimension 3\nVertices\n99999999\n0 0 0 1\n");
  CHECK_THROWS_WITH(read_medit(huge), Contains("d.mesh:4: the number of vertices 99999999 is more than the file holds"));
  const std::string junk = write_file("c.mesh", "\x01\x02garbage\xff\n");
  CHECK_THROWS_AS(read_medit(junk), InputError);
}

TEST_CASE("unknown domain specs are rejected") {
  CHECK_THROWS_WITH(load_domain("cylinder"), Contains("unknown domain"));
  CHECK_THROWS_WITH(load_domain("box:1,2"), Contains("expected 6 numbers"));
  CHECK_THROWS_WITH(load_domain("torus:0.1,1"), Contains("R > r > 0"));
}

TEST_CASE("point location finds the containing tetrahedron") {
  const Domain d = make_cube_grid(4);
  CHECK(d.locate(Vec3(0.3, 0.6, 0.2)) >= 0);
  CHECK(d.locate(Vec3(1.3, 0.6, 0.2)) < 0);
}

TEST_CASE("Gmsh .msh files written by gmsh itself (2.2 and 4.1) are read with their physical tags") {
  const std::string geo = write_file("box.geo",
                                     "SetFactory(\"OpenCASCADE\");\nBox(1) = {0, 0, 0, 1, 2, 1};\n"
                                     "Physical Volume(7) = {1};\nMesh.CharacteristicLengthMax = 0.4;\n");
  for (const char* format : {"msh22", "msh41"}) {
    const std::string out = scratch("box_") + std::string(format) + ".msh";
    test::require_program("gmsh", "gmsh");
    const std::string cmd = "gmsh -3 " + geo + " -format " + format + " -o " + out + " > /dev/null 2>&1";
    REQUIRE(std::system(cmd.c_str()) == 0);
    const Domain d = load_domain(out);
    INFO(format);
    CHECK(d.volume() == Approx(2.0).epsilon(1e-12));
    CHECK(d.is_convex());
    for (int r : d.tet_region()) CHECK(r == 7);
  }
}

TEST_CASE("malformed Gmsh files name the line") {
  const std::string head = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n";
  CHECK_THROWS_WITH(read_gmsh(write_file("a.msh", head + "$Nodes\n4\n1 0 0 0\n2 1 0 0\n")),
                    Contains("a.msh:7: expected a node line but the file ended"));
  CHECK_THROWS_WITH(read_gmsh(write_file("b.msh", head + "$Nodes\n1\n1 0 zero 0\n$EndNodes\n")),
                    Contains("b.msh:6: expected 'tag x y z'"));
  CHECK_THROWS_WITH(read_gmsh(write_file("c.msh", "$MeshFormat\n4.1 1 8\n$EndMeshFormat\n")),
                    Contains("binary"));
  CHECK_THROWS_WITH(read_gmsh(write_file("d.msh", "")), Contains("empty"));
  CHECK_THROWS_AS(read_gmsh(write_file("e.msh", "\x7f\x45\x4c\x46\x02\x01\x01garbage\n")), InputError);
  CHECK_THROWS_WITH(read_gmsh(write_file("f.msh", head + "$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n"
                                                          "$EndNodes\n$Elements\n1\n1 4 0 1 2 3 9\n$EndElements\n")),
                    Contains("unknown node 9"));
  CHECK_THROWS_WITH(read_gmsh(write_file("g.msh", head + "$Nodes\n1\n1 0 0 0\n$EndNodes\n")), Contains("no tetrahedra"));
}

TEST_CASE("Gmsh physical surfaces become named surface labels") {
  const std::string geo = write_file("labelled.geo",
                                     "SetFactory(\"OpenCASCADE\");\nBox(1) = {0, 0, 0, 1, 1, 1};\n"
                                     "Physical Volume(1) = {1};\nPhysical Surface(\"inlet\", 3) = {1};\n"
                                     "Physical Surface(\"sides\", 4) = {2, 3, 4, 5, 6};\n"
                                     "Mesh.CharacteristicLengthMax = 0.5;\n");
  for (const char* format : {"msh22", "msh41"}) {
    const std::string out = scratch("labelled_") + std::string(format) + ".msh";
    test::require_program("gmsh", "gmsh");
    REQUIRE(std::system(("gmsh -3 " + geo + " -format " + format + " -o " + out + " > /dev/null 2>&1").c_str()) == 0);
    const Domain d = load_domain(out);
    INFO(format);
    std::map<int, double> area;
    for (std::size_t i = 0; i < d.boundary_triangles().size(); ++i) {
      const auto& t = d.boundary_triangles()[i];
      area[d.boundary_labels()[i]] +=
          0.5 * (d.points()[t[1]] - d.points()[t[0]]).cross(d.points()[t[2]] - d.points()[t[0]]).norm();
    }
    REQUIRE(area.size() == 2);
    CHECK(area[3] == Approx(1.0).epsilon(1e-12));
    CHECK(area[4] == Approx(5.0).epsilon(1e-12));
    CHECK(d.label_names().at(3) == "inlet");
    CHECK(d.label_names().at(4) == "sides");
    CHECK(d.is_convex());  // each wall carries one label
  }
}

TEST_CASE("Medit triangle references become surface labels") {
  // One tetrahedron; its face x = 0 (points 1, 3, 4) is labelled 5.
  const std::string mesh = write_file("tet.mesh",
                                      "MeshVersionFormatted 2\nDimension 3\nVertices\n4\n0 0 0 0\n1 0 0 0\n"
                                      "0 1 0 0\n0 0 1 0\nTetrahedra\n1\n1 2 3 4 0\nTriangles\n1\n1 4 3 5\nEnd\n");
  const Domain d = read_medit(mesh);
  int labelled = 0;
  for (int l : d.boundary_labels()) labelled += l == 5;
  CHECK(labelled == 1);
  CHECK(d.boundary_labels().size() == 4);
}
