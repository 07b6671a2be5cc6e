// Reading polyhedral meshes back: VTU and OpenFOAM polyMesh, well-formed,
// truncated, damaged and garbage. Also built with AddressSanitizer.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>

#include "cvtmesh/engine/error.hpp"
#include "cvtmesh/io/openfoam_writer.hpp"
#include "cvtmesh/io/polymesh_io.hpp"
#include "cvtmesh/postprocess/mesh_check.hpp"
#include "support/files.hpp"
#include "support/fuzz_input.hpp"
#include "support/polyhedra_vtu.hpp"

using namespace cvtmesh;
using test::scratch;
using test::write_file;

namespace {

// Two unit-height boxes side by side over the 3 x 2 x 2 points they use.
std::string two_boxes() {
  std::vector<std::array<double, 3>> pts;
  for (int z = 0; z < 2; ++z)
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 3; ++x) pts.push_back({0.5 * x, 1.0 * y, 1.0 * z});
  auto pid = [](int x, int y, int z) { return x + 3 * (y / 2) + 6 * z; };
  return test::polyhedra_vtu(pts, {test::box_faces(pid, 0, 1, 0, 2), test::box_faces(pid, 1, 2, 0, 2)});
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// Reading must either succeed or throw InputError: never crash or hang.
void read_or_reject(const std::string& path) {
  std::vector<std::string> problems;
  try {
    read_polymesh(path, problems);
  } catch (const InputError&) {
  }
}

}  // namespace

TEST_CASE("a VTU of polyhedra is read with its faces matched between cells") {
  std::vector<std::string> problems;
  const PolyMesh mesh = read_polymesh(write_file("io_two.vtu", two_boxes()), problems);
  CHECK(problems.empty());
  CHECK(mesh.cell_count() == 2);
  CHECK(mesh.face_count() == 11);
  CHECK(std::count_if(mesh.neighbour.begin(), mesh.neighbour.end(), [](int n) { return n >= 0; }) == 1);
  CHECK(check_mesh(mesh, 1.0).valid);
}

TEST_CASE("OpenFOAM cases, ASCII and binary, are read back as written") {
  std::vector<std::string> problems;
  const PolyMesh mesh = read_polymesh(write_file("io_two_foam.vtu", two_boxes()), problems);
  for (bool binary : {false, true}) {
    const std::string dir = scratch("io_case") + std::to_string(binary);
    write_openfoam(dir, mesh, binary);
    const PolyMesh back = read_polymesh(dir, problems);
    CHECK(problems.empty());
    CHECK(back.cell_count() == 2);
    CHECK(back.face_count() == 11);
    CHECK(back.points == mesh.points);
    CHECK(check_mesh(back, 1.0).valid);
    const PolyMesh poly = read_polymesh(dir + "/constant/polyMesh", problems);
    CHECK(poly.face_count() == 11);
  }
}

TEST_CASE("an OpenFOAM case's cellZones are read back as the cells' regions") {
  std::vector<std::string> problems;
  PolyMesh mesh = read_polymesh(write_file("io_two_zones.vtu", two_boxes()), problems);
  mesh.cell_region = {3, 7};
  for (bool binary : {false, true}) {
    const std::string dir = scratch("io_zones") + std::to_string(binary);
    write_openfoam(dir, mesh, binary);
    const PolyMesh back = read_polymesh(dir, problems);
    CHECK(back.cell_region == std::vector<int>{3, 7});
  }
  // Zones named otherwise are numbered by their place; a cell in none is region 0.
  const std::string dir = scratch("io_zones_named");
  write_openfoam(dir, mesh, false);
  const std::string zones = dir + "/constant/polyMesh/cellZones";
  const std::string text = slurp(zones);
  const std::size_t head = text.find('}') + 1;
  auto put = [&](const std::string& t) { std::ofstream(zones, std::ios::binary) << t; };
  put(text.substr(0, head) + "\n1\n(\nrock\n{\n    type cellZone;\n    cellLabels List<label> 1(1);\n}\n)\n");
  CHECK(read_polymesh(dir, problems).cell_region == std::vector<int>{0, 1});
  put(text.substr(0, head) + "\n1\n(\nrock\n{\n    cellLabels List<label> 1(2);\n}\n)\n");
  CHECK_THROWS_WITH(read_polymesh(dir, problems), Catch::Contains("zone rock has cell 2 of 2"));
  // Cut anywhere, the file is refused, never read in part.
  for (std::size_t cut = head; cut + 2 < text.size(); cut += 5) {
    put(text.substr(0, cut));
    INFO("cellZones cut at " << cut);
    CHECK_THROWS_AS(read_polymesh(dir, problems), InputError);
  }
}

TEST_CASE("truncated, damaged and garbage meshes are rejected without crashing") {
  const std::string vtu = two_boxes();
  for (std::size_t cut = 0; cut < vtu.size(); cut += 37) read_or_reject(write_file("io_cut.vtu", vtu.substr(0, cut)));
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    std::string damaged = vtu;
    for (int k = 0; k < 3; ++k) damaged[rng() % damaged.size()] = static_cast<char>("0123456789-< >\"x"[rng() % 16]);
    read_or_reject(write_file("io_damaged.vtu", damaged));
  }
  std::vector<std::string> problems;
  CHECK_THROWS_AS(read_polymesh(write_file("io_empty.vtu", ""), problems), InputError);
  CHECK_THROWS_AS(read_polymesh(write_file("io_garbage.vtu", std::string("\x89PNG\r\n\x1a\n\0\0\0", 11)), problems),
                  InputError);
  CHECK_THROWS_AS(read_polymesh(scratch("io_missing.vtu"), problems), InputError);

  const PolyMesh mesh = read_polymesh(write_file("io_two_cut.vtu", vtu), problems);
  for (bool binary : {false, true}) {
    const std::string dir = scratch("io_cutcase") + std::to_string(binary);
    for (const char* file : {"points", "faces", "owner", "neighbour"}) {
      write_openfoam(dir, mesh, binary);
      const std::string path = dir + "/constant/polyMesh/" + file;
      const std::string whole = slurp(path);
      for (std::size_t cut = 0; cut < whole.size(); cut += 13) {
        std::ofstream(path, std::ios::binary) << whole.substr(0, cut);
        INFO(path << " cut at " << cut);
        CHECK_THROWS_AS(read_polymesh(dir, problems), InputError);
      }
    }
  }
}

namespace {
// A polyMesh directory from a fuzzer's input: its files in order, separated by lines "%%".
std::string fuzzed_polymesh(const std::string& name) {
  std::ifstream in(std::string(CVTMESH_TEST_DATA "/fuzz/") + name, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string dir = scratch("fuzz-" + name);
  std::filesystem::create_directories(dir);
  const std::vector<std::string> part = test::fuzz_input_parts(text, 5);
  const char* file[] = {"points", "faces", "owner", "neighbour", "boundary"};
  for (int k = 0; k < 5; ++k) std::ofstream(dir + "/" + file[k], std::ios::binary) << part[k];
  return dir;
}
}  // namespace

TEST_CASE("OpenFOAM inputs the fuzzer found are rejected by name or read") {
  std::vector<std::string> problems;
  // A label beyond the range of a label (undefined behaviour when it was cast).
  CHECK_THROWS_WITH(read_polymesh(fuzzed_polymesh("openfoam-label-overflow"), problems),
                    Catch::Matchers::Contains("an integer label"));
  // Owners naming a billion cells that no face bounds (it ran out of time).
  CHECK_THROWS_WITH(read_polymesh(fuzzed_polymesh("openfoam-cells-without-faces"), problems),
                    Catch::Matchers::Contains("has no faces"));
  // Binary face offsets below zero (read before the array).
  CHECK_THROWS_WITH(read_polymesh(fuzzed_polymesh("openfoam-negative-face-offset"), problems),
                    Catch::Matchers::Contains("face offsets out of order"));
  // An empty binary list (a null pointer passed to memcpy): whatever the file's
  // fate, under the sanitizers it must not be undefined behaviour.
  try {
    const PolyMesh mesh = read_polymesh(fuzzed_polymesh("openfoam-empty-binary-list"), problems);
    check_mesh(mesh, 0.0);
  } catch (const InputError&) {
  }
}
