// Readers of the meshes and surfaces users already have: files written by
// gmsh and VTK themselves, and malformed, truncated, empty and binary-garbage
// files for every format.
#include <catch2/catch.hpp>
#include <cstring>
#include <fstream>
#include <iterator>

#include "cvtmesh/engine/error.hpp"
#include "cvtmesh/io/domain_io.hpp"
#include "cvtmesh/io/surface_io.hpp"
#include "cvtmesh/io/vtk_io.hpp"
#include "support/files.hpp"
#include "support/tools.hpp"

using namespace cvtmesh;
using Catch::Matchers::Contains;
using test::scratch;
using test::write_file;

namespace {

const char* kBoxGeo =
    "SetFactory(\"OpenCASCADE\");\nBox(1) = {0, 0, 0, 1, 2, 1};\nPhysical Volume(7) = {1};\n"
    "Mesh.CharacteristicLengthMax = 0.4;\n";

// The unit cube's corners and its six faces, outward.
const char* kCubeOff =
    "OFF\n8 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
    "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 2 3 7 6\n4 1 2 6 5\n4 0 4 7 3\n";

std::string cube_obj(bool open = false) {
  std::string s = "# a cube\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n";
  s += "g bottom\nf 1 4 3 2\ng rest\nf 5 6 7 8\nf 1/1 2/1 6/1 5/1\nf 3 4 8 7\nf 2 3 7 6\n";
  if (!open) s += "f -8 -4 -1 -5\n";  // relative indices: 1 5 8 4
  return s;
}

std::string stl_binary(const std::vector<std::array<Vec3, 3>>& tris) {
  std::string s(80, ' ');
  const std::uint32_t n = static_cast<std::uint32_t>(tris.size());
  s.append(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : tris) {
    float rec[12] = {0, 0, 0};
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j) rec[3 + 3 * k + j] = static_cast<float>(t[k][j]);
    s.append(reinterpret_cast<const char*>(rec), 48);
    s.append(2, '\0');
  }
  return s;
}

// The unit cube as 12 outward triangles.
std::vector<std::array<Vec3, 3>> cube_triangles() {
  const int quads[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
  auto corner = [](int i) { return Vec3(i == 1 || i == 2 || i == 5 || i == 6, i == 2 || i == 3 || i == 6 || i == 7, i >= 4); };
  std::vector<std::array<Vec3, 3>> t;
  for (const auto& q : quads) {
    t.push_back({corner(q[0]), corner(q[1]), corner(q[2])});
    t.push_back({corner(q[0]), corner(q[2]), corner(q[3])});
  }
  return t;
}

}  // namespace

TEST_CASE("VTK tetrahedral meshes written by gmsh and by VTK (.vtk 2.0 and 5.1, ASCII and binary .vtu) are read") {
  const std::string geo = write_file("readers_box.geo", kBoxGeo);
  const std::string vtk2 = scratch("readers_box.vtk");
  test::require_program("gmsh", "gmsh");
  REQUIRE(std::system(("gmsh -3 " + geo + " -format vtk -o " + vtk2 + " > /dev/null 2>&1").c_str()) == 0);
  const std::string vtu = scratch("readers_box.vtu"), vtk51 = scratch("readers_box51.vtk"),
                    prefix = scratch("readers_box");
  test::require_python_vtk();
  REQUIRE(std::system(("/usr/bin/python3 " CVTMESH_TEST_SCRIPTS "/make_vtk_inputs.py " + vtk2 + " " + vtu + " " +
                       vtk51 + " " + prefix).c_str()) == 0);
  std::vector<std::string> paths = {vtk2, vtu, vtk51};
  for (const char* v : {"appended-raw-zlib", "appended-raw", "appended-base64-zlib", "appended-base64",
                        "inline-base64-zlib", "inline-base64", "inline-base64-uint32"})
    paths.push_back(prefix + "-" + v + ".vtu");
  const Domain ascii = load_domain(vtu);
  for (const std::string& path : paths) {
    INFO(path);
    const Domain d = load_domain(path);
    CHECK(d.volume() == Approx(2.0).epsilon(1e-6));
    CHECK(d.is_convex());
    if (path != vtk2) {
      for (int r : d.tet_region()) CHECK(r == 5);
      REQUIRE(d.points().size() == ascii.points().size());
      for (std::size_t k = 0; k < d.points().size(); ++k) CHECK((d.points()[k] - ascii.points()[k]).norm() < 1e-6);
      CHECK(d.tets() == ascii.tets());
    }
  }
}

TEST_CASE("corrupt binary VTU files are rejected, never read out of bounds") {
  const std::string geo = write_file("readers_corrupt.geo", kBoxGeo);
  const std::string vtk2 = scratch("corrupt.vtk"), prefix = scratch("corrupt");
  test::require_program("gmsh", "gmsh");
  REQUIRE(std::system(("gmsh -3 " + geo + " -format vtk -o " + vtk2 + " > /dev/null 2>&1").c_str()) == 0);
  test::require_python_vtk();
  REQUIRE(std::system(("/usr/bin/python3 " CVTMESH_TEST_SCRIPTS "/make_vtk_inputs.py " + vtk2 + " " + prefix +
                       ".vtu " + prefix + "51.vtk " + prefix).c_str()) == 0);
  for (const char* variant : {"appended-raw-zlib", "appended-raw", "appended-base64-zlib", "inline-base64-zlib",
                              "inline-base64"}) {
    std::ifstream in(prefix + "-" + variant + ".vtu", std::ios::binary);
    const std::string good((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const bool appended = good.find("<AppendedData") != std::string::npos;
    const std::size_t data = appended ? good.find('_', good.find("<AppendedData")) + 1
                                      : good.find('>', good.find("format=\"binary\"")) + 1;
    auto rejected = [&](const std::string& text, const std::string& why) {
      const std::string path = write_file("corrupt.vtu", text);
      INFO(variant << ": " << why);
      CHECK_THROWS_AS(read_vtk_grid(path), InputError);
    };
    rejected(good.substr(0, data + 40), "cut short");
    std::string big = good;
    for (int k = 0; k < 8; ++k) big[data + k] = appended && good.find("encoding=\"raw\"") != std::string::npos ? '\xff' : '/';
    rejected(big, "a first header word larger than the file");
    std::string garbled = good;
    for (std::size_t k = data + 48; k < std::min(garbled.size(), data + 400); ++k) garbled[k] = 'x';
    if (good.find("vtkZLibDataCompressor") != std::string::npos) {
      rejected(garbled, "garbled compressed bytes");
    } else {
      // Uncompressed bytes carry no check: garbled coordinates are just other
      // numbers. They must still be read within bounds, or rejected.
      try {
        read_vtk_grid(write_file("garbled.vtu", garbled));
      } catch (const InputError&) {
      }
    }
    if (appended) {
      std::string offset = good;
      const std::size_t at = offset.find("offset=\"") + 8;
      offset.replace(at, 1, "99999999");
      rejected(offset, "an offset past the data");
    }
  }
}

#ifdef CVTMESH_WITH_TETGEN
TEST_CASE("closed surfaces (OFF, OBJ, ASCII and binary STL) are tetrahedralised by TetGen") {
  REQUIRE(surfaces_supported());
  const Domain off = load_domain(write_file("cube.off", kCubeOff));
  CHECK(off.volume() == Approx(1.0).epsilon(1e-12));
  const Domain obj = load_domain(write_file("cube.obj", cube_obj()));
  CHECK(obj.volume() == Approx(1.0).epsilon(1e-12));
  // OBJ groups become named labels: the bottom face is one of them.
  REQUIRE(obj.label_names().size() == 2);
  double bottom = 0;
  for (std::size_t i = 0; i < obj.boundary_triangles().size(); ++i)
    if (obj.label_names().at(obj.boundary_labels()[i]) == "bottom") {
      const auto& t = obj.boundary_triangles()[i];
      bottom += 0.5 * (obj.points()[t[1]] - obj.points()[t[0]]).cross(obj.points()[t[2]] - obj.points()[t[0]]).norm();
    }
  CHECK(bottom == Approx(1.0).epsilon(1e-12));
  const Domain stl = load_domain(write_file("cube_binary.stl", stl_binary(cube_triangles())));
  CHECK(stl.volume() == Approx(1.0).epsilon(1e-6));
  // A volume bound through the TetGen switches refines the VOI.
  const Domain fine = load_domain(write_file("cube_fine.off", kCubeOff), "pq1.414a0.001");
  CHECK(fine.tets().size() > 5 * off.tets().size());
}

TEST_CASE("an STL surface written by gmsh itself is read") {
  const std::string geo = write_file("readers_box_stl.geo", kBoxGeo);
  const std::string stl = scratch("readers_box.stl");
  test::require_program("gmsh", "gmsh");
  REQUIRE(std::system(("gmsh -2 -save_all " + geo + " -format stl -o " + stl + " > /dev/null 2>&1").c_str()) == 0);
  const Domain d = load_domain(stl);
  CHECK(d.volume() == Approx(2.0).epsilon(1e-6));
}
#else
TEST_CASE("built without TetGen, a closed surface is read, then refused by name") {
  REQUIRE_FALSE(surfaces_supported());
  const Surface obj = read_surface(write_file("cube.obj", cube_obj()));
  CHECK(obj.label_name.size() == 2);
  CHECK_THROWS_WITH(load_domain(write_file("cube.off", kCubeOff)),
                    Contains("cube.off: surface inputs need TetGen") && Contains("CVTMESH_WITH_TETGEN=OFF"));
}
#endif

TEST_CASE("open or inconsistently oriented surfaces are rejected before TetGen") {
  CHECK_THROWS_WITH(load_domain(write_file("open.obj", cube_obj(true))), Contains("open"));
  std::string flipped = kCubeOff;
  flipped.replace(flipped.find("4 0 3 2 1"), 9, "4 0 1 2 3");
  CHECK_THROWS_WITH(load_domain(write_file("flipped.off", flipped)), Contains("not consistently oriented"));
  CHECK_THROWS_WITH(load_domain(write_file("tiny.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")),
                    Contains("at least 4 facets"));
  CHECK_THROWS_WITH(load_domain(write_file("cube_sw.off", kCubeOff), "q1.414"), Contains("must contain 'p'"));
  CHECK_THROWS_WITH(load_domain(write_file("cube_sw2.off", kCubeOff), "p;rm"), Contains("contain ';'"));
}

TEST_CASE("malformed surfaces and VTK files name the line") {
  CHECK_THROWS_WITH(load_domain(write_file("bad1.off", "OFF\n8 6 0\n0 0 0\n1 0 zero\n")),
                    Contains("bad1.off:4: expected a vertex coordinate"));
  CHECK_THROWS_WITH(load_domain(write_file("bad2.off", std::string(kCubeOff) + "4 0 1 2 99\n")),
                    Contains("bad2.off:17"));
  CHECK_THROWS_WITH(load_domain(write_file("bad3.off", "OFF\n8 6 0\n0 0 0\n")), Contains("but the file ended"));
  CHECK_THROWS_WITH(load_domain(write_file("bad4.obj", "v 0 0 0\nf 1 2 3\n")), Contains("bad4.obj:2: vertex index 2"));
  CHECK_THROWS_WITH(load_domain(write_file("bad5.obj", "v 0 0\n")), Contains("bad5.obj:1: expected 'v x y z'"));
  CHECK_THROWS_WITH(load_domain(write_file("bad6.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n")),
                    Contains("bad6.stl:4: expected 'endloop'"));
  CHECK_THROWS_WITH(load_domain(write_file("bad7.vtk", "# vtk DataFile Version 3.0\nt\nASCII\nDATASET UNSTRUCTURED_GRID\n"
                                                       "POINTS 4 double\n0 0 0 1 0 0 0 1 0\n")),
                    Contains("bad7.vtk:6: expected a point coordinate but the file ended"));
  CHECK_THROWS_WITH(load_domain(write_file("bad8.vtk", "# vtk DataFile Version 3.0\nt\nBINARY\n")), Contains("binary"));
  CHECK_THROWS_WITH(
      load_domain(write_file("bad9.vtu", "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\">\n<UnstructuredGrid>\n"
                                         "<Piece NumberOfPoints=\"1\" NumberOfCells=\"0\">\n<Points>\n"
                                         "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"binary\">\n")),
      Contains("bad9.vtu:6: expected </DataArray>"));
  // A decoding error names the file and line once.
  CHECK_THROWS_WITH(
      load_domain(write_file("badtype.vtu", "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\">\n<UnstructuredGrid>\n"
                                            "<Piece NumberOfPoints=\"1\" NumberOfCells=\"0\">\n<Points>\n"
                                            "<DataArray type=\"Float65\" NumberOfComponents=\"3\" format=\"binary\">"
                                            "AAAAAAAAAAA=</DataArray>\n")),
      Catch::Matchers::Matches("[^:]*badtype\\.vtu:6: expected a data type VTK writes \\(found \"Float65\"\\)"));
  CHECK_THROWS_WITH(
      load_domain(write_file("bad10.vtu", "<VTKFile type=\"UnstructuredGrid\">\n<Piece NumberOfPoints=\"1\" NumberOfCells=\"0\">"
                                          "\n<Points>\n<DataArray format=\"ascii\">\n0 0 x\n</DataArray>\n")),
      Contains("bad10.vtu:5: expected a number"));
  CHECK_THROWS_WITH(load_domain(write_file("bad11.vtu", "<VTKFile type=\"PolyData\">\n")), Contains("UnstructuredGrid"));
  // Hexahedra are not a tetrahedral VOI.
  CHECK_THROWS_WITH(
      load_domain(write_file("hex.vtk", "# vtk DataFile Version 3.0\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 8 double\n"
                                        "0 0 0 1 0 0 1 1 0 0 1 0 0 0 1 1 0 1 1 1 1 0 1 1\nCELLS 1 9\n8 0 1 2 3 4 5 6 7\n"
                                        "CELL_TYPES 1\n12\n")),
      Contains("type 12"));
}

TEST_CASE("empty, truncated and binary-garbage files are rejected by every reader") {
  std::string garbage = "\x7f\x45\x4c\x46\x02\x01\x01";
  for (int k = 0; k < 300; ++k) garbage.push_back(static_cast<char>((k * 37 + 11) % 256));
  for (const char* ext : {".off", ".obj", ".stl", ".vtu", ".vtk", ".msh", ".mesh", ".node"}) {
    INFO(ext);
    CHECK_THROWS_AS(load_domain(write_file(std::string("empty") + ext, "")), InputError);
    CHECK_THROWS_AS(load_domain(write_file(std::string("garbage") + ext, garbage)), InputError);
  }
  const std::string off = kCubeOff;
  for (std::size_t cut : {5ul, 20ul, off.size() / 2, off.size() - 4}) {
    INFO(cut);
    CHECK_THROWS_AS(load_domain(write_file("cut.off", off.substr(0, cut))), InputError);
  }
  const std::string stl = stl_binary(cube_triangles());
  CHECK_THROWS_AS(load_domain(write_file("cut.stl", stl.substr(0, stl.size() - 10))), InputError);
  const std::string obj = cube_obj();
  CHECK_THROWS_AS(load_domain(write_file("cut.obj", obj.substr(0, obj.size() / 2))), InputError);
}

TEST_CASE("inputs the fuzzer found are rejected by name") {
  const std::string data = CVTMESH_TEST_DATA "/fuzz/";
  // An entity tag beyond int's range (undefined behaviour when it was cast).
  CHECK_THROWS_WITH(read_gmsh(data + "gmsh-entity-tag-overflow.msh"), Contains("an entity tag"));
  // NumberOfPoints beyond long's range, read as LONG_MAX (3 * np overflowed).
  CHECK_THROWS_WITH(read_vtk_grid(data + "vtu-point-count-overflow.vtu"), Contains("NumberOfPoints in 0.."));
}
