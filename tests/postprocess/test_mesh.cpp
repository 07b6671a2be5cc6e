#include <catch2/catch.hpp>
#include <algorithm>
#include <array>
#include <fstream>
#include <random>
#include <set>

#include "cvtmesh/engine/builtin_domains.hpp"
#include "cvtmesh/engine/error.hpp"
#include "cvtmesh/engine/field.hpp"
#include "cvtmesh/engine/sampling.hpp"
#include "cvtmesh/io/domain_io.hpp"
#include "cvtmesh/io/openfoam_writer.hpp"
#include "cvtmesh/io/vtk_io.hpp"
#include "cvtmesh/io/vtu_writer.hpp"
#include "cvtmesh/postprocess/build_mesh.hpp"
#include "cvtmesh/postprocess/mesh_check.hpp"
#include "support/files.hpp"

using namespace cvtmesh;
using test::scratch;

namespace {
void check_conforming(const Region& region, const std::vector<Vec3>& seeds) {
  const PolyMesh mesh = build_mesh(region, seeds);
  const MeshCheck check = check_mesh(mesh, region.volume());
  for (const auto& p : check.problems) UNSCOPED_INFO(p);
  CHECK(check.valid);
  CHECK(check.open_cells == 0);
  CHECK(check.total_volume == Approx(region.volume()).epsilon(1e-9));
  // Each interior face joins two distinct cells; each pair of cells shares at most one face
  // in a convex region.
  for (int f = 0; f < mesh.face_count(); ++f) CHECK(mesh.owner[f] != mesh.neighbour[f]);
}
}  // namespace

TEST_CASE("cells welded along the Hilbert curve, forgetting finished names, still share every point") {
  // 12,000 seeds: three blocks of cells, so names made in one block are
  // looked up, or forgotten, in the next.
  const Domain torus = make_torus(1, 0.35);
  const std::vector<Vec3> seeds = sample_seeds(torus, make_field("iso", torus), 12000, 5);
  const PolyMesh mesh = build_mesh(Region::voi(torus), seeds);
  const MeshCheck check = check_mesh(mesh, torus.volume());
  for (const auto& p : check.problems) UNSCOPED_INFO(p);
  CHECK(check.valid);
  CHECK(mesh.cell_count() == 12000);
  // A point forgotten too early would come back as a second point at the same place.
  std::vector<std::array<double, 3>> at;
  for (const Vec3& p : mesh.points) at.push_back({p.x(), p.y(), p.z()});
  std::sort(at.begin(), at.end());
  CHECK(std::adjacent_find(at.begin(), at.end()) == at.end());
  // Owners are the cells welded first: numbered below their neighbours.
  for (int f = 0; f < mesh.face_count(); ++f)
    if (mesh.neighbour[f] >= 0) CHECK(mesh.owner[f] < mesh.neighbour[f]);
  // Numbered along the curve: neighbouring cells have nearby numbers.
  double gap = 0;
  int interior = 0;
  for (int f = 0; f < mesh.face_count(); ++f)
    if (mesh.neighbour[f] >= 0) gap += mesh.neighbour[f] - mesh.owner[f], ++interior;
  CHECK(gap / interior < 0.05 * mesh.cell_count());
}

TEST_CASE("meshes of a box region are conforming and tile it") {
  Box b;
  b.hi = Vec3(1, 2, 0.5);
  const Domain cube = make_cube_grid(2);
  check_conforming(Region::of_box(b), sample_seeds(b, make_field("iso", cube), 300, 31));
}

TEST_CASE("meshes of a convex VOI are conforming and tile it") {
  const Domain cube = make_cube_grid(5);
  check_conforming(Region::voi(cube), sample_seeds(cube, make_field("levy", cube), 400, 37));
}

TEST_CASE("meshes of non-convex VOIs are conforming and tile them") {
  SECTION("torus") {
    const Domain torus = load_domain("torus");
    check_conforming(Region::voi(torus), sample_seeds(torus, make_field("iso", torus), 500, 41));
  }
  SECTION("sphere with a hole") {
    const Domain hole = load_domain("sphere-hole");
    check_conforming(Region::voi(hole), sample_seeds(hole, make_field("iso", hole), 400, 43));
  }
}

TEST_CASE("neighbouring cells share face points, not copies of them") {
  const Domain cube = make_cube_grid(3);
  const PolyMesh mesh = build_mesh(Region::voi(cube), sample_seeds(cube, make_field("iso", cube), 100, 47));
  // Points are unique: no two points at the same place.
  std::set<std::array<double, 3>> seen;
  for (const Vec3& p : mesh.points) CHECK(seen.insert({p.x(), p.y(), p.z()}).second);
}

TEST_CASE("a mesh with a missing face is reported open") {
  const Domain cube = make_cube_grid(2);
  PolyMesh mesh = build_mesh(Region::voi(cube), sample_seeds(cube, make_field("iso", cube), 30, 53));
  mesh.owner.pop_back();
  mesh.neighbour.pop_back();
  mesh.face_offset.pop_back();
  mesh.face_points.resize(mesh.face_offset.back());
  const MeshCheck check = check_mesh(mesh, cube.volume());
  CHECK_FALSE(check.valid);
  CHECK(check.open_cells >= 1);
}

TEST_CASE("the VTU writer writes whole files with one value per cell") {
  const Domain cube = make_cube_grid(2);
  const PolyMesh mesh = build_mesh(Region::voi(cube), sample_seeds(cube, make_field("iso", cube), 20, 59));
  const std::string path = scratch("mesh.vtu");
  std::vector<double> ids(mesh.cell_seed.begin(), mesh.cell_seed.end());
  write_vtu(path, mesh, {{"seed_id", ids}});
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK(text.find("NumberOfCells=\"" + std::to_string(mesh.cell_count()) + "\"") != std::string::npos);
  CHECK(text.find("faceoffsets") != std::string::npos);
  CHECK_THROWS(write_vtu(path, mesh, {{"bad", {1.0}}}));
  CHECK_THROWS_AS(write_vtu("/nonexistent-dir/x.vtu", mesh, {}), InputError);
}

TEST_CASE("binary and ASCII VTU files read back to the same grid, binary bit for bit") {
  const Domain cube = make_cube_grid(2);
  // Enough cells for the faces and connectivity to span several of the
  // writer's 1 MiB compression blocks, which it fills cell by cell.
  const PolyMesh mesh = build_mesh(Region::voi(cube), sample_seeds(cube, make_field("iso", cube), 6000, 61));
  std::vector<double> ids(mesh.cell_seed.begin(), mesh.cell_seed.end()), third(ids.size());
  for (std::size_t c = 0; c < third.size(); ++c) third[c] = (c + 1) / 3.0;
  const std::string bin = scratch("binary.vtu"), txt = scratch("ascii.vtu");
  write_vtu(bin, mesh, {{"seed_id", ids}, {"third", third}});
  write_vtu(txt, mesh, {{"seed_id", ids}, {"third", third}}, VtuEncoding::Ascii);
  const VtkGrid a = read_vtk_grid(bin), b = read_vtk_grid(txt);
  REQUIRE(a.points.size() == mesh.points.size());
  for (std::size_t k = 0; k < a.points.size(); ++k) {
    CHECK(a.points[k] == mesh.points[k]);
    CHECK(b.points[k] == mesh.points[k]);  // 17 digits round-trip doubles
  }
  CHECK(a.connectivity == b.connectivity);
  CHECK(a.offsets == b.offsets);
  CHECK(a.faces == b.faces);
  CHECK(8 * a.faces.size() > (2u << 20));
  CHECK(8 * a.connectivity.size() > (1u << 20));
  CHECK(a.face_offsets == b.face_offsets);
  CHECK(a.types == b.types);
  CHECK(static_cast<int>(a.types.size()) == mesh.cell_count());
  CHECK(a.cell_array({"third"}) == third);
  CHECK(a.cell_array({"third"}) == b.cell_array({"third"}));
  CHECK(a.cell_array({"seed_id"}) == ids);
  std::ifstream in(bin, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK(bytes.find(vtu_compression_available() ? "compressor=\"vtkZLibDataCompressor\"" : "header_type") !=
        std::string::npos);
}


namespace {
std::vector<long> read_labels(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line) && line != "}") {
  }
  long n = 0;
  in >> n;
  char paren;
  in >> paren;
  std::vector<long> v(n);
  for (long& x : v) in >> x;
  return v;
}
}  // namespace

TEST_CASE("the OpenFOAM case lists internal faces first, upper-triangular, owner below neighbour") {
  const Domain cube = make_cube_grid(3);
  const PolyMesh mesh = build_mesh(Region::voi(cube), sample_seeds(cube, make_field("iso", cube), 80, 61));
  const std::string dir = scratch("foam");
  write_openfoam(dir, mesh);
  const auto owner = read_labels(dir + "/constant/polyMesh/owner");
  const auto neighbour = read_labels(dir + "/constant/polyMesh/neighbour");
  REQUIRE(static_cast<int>(owner.size()) == mesh.face_count());
  REQUIRE(!neighbour.empty());
  for (std::size_t f = 0; f < neighbour.size(); ++f) {
    CHECK(owner[f] < neighbour[f]);
    if (f > 0) CHECK(std::make_pair(owner[f - 1], neighbour[f - 1]) <= std::make_pair(owner[f], neighbour[f]));
  }
  for (const char* file : {"points", "faces", "boundary"})
    CHECK(std::ifstream(dir + "/constant/polyMesh/" + file).good());
  for (const char* file : {"controlDict", "fvSchemes", "fvSolution"}) CHECK(std::ifstream(dir + "/system/" + file).good());
  // Writing again replaces the case whole.
  write_openfoam(dir, mesh);
  CHECK(read_labels(dir + "/constant/polyMesh/owner").size() == owner.size());
  CHECK_THROWS_AS(write_openfoam("/nonexistent-dir/case", mesh), InputError);
}
