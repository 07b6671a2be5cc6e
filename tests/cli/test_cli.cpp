// The command line as a user meets it: exit codes, messages, files.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <array>
#include <fstream>
#include <functional>
#include <vector>
#include <algorithm>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

#include "support/files.hpp"
#include "support/tools.hpp"
#include "support/polyhedra_vtu.hpp"

namespace {

using cvtmesh::test::scratch;
using cvtmesh::test::write_file;

struct Outcome {
  int code;
  std::string out, err;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

Outcome run(const std::string& args) {
  const std::string out = scratch("stdout"), err = scratch("stderr");
  const std::string cmd = std::string(CVTMESH_BIN_DIR) + "/cvtmesh " + args + " >" + out + " 2>" + err;
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

bool exists(const std::string& path) { return std::ifstream(path).good(); }

// One line on stderr, exit code 2, no output file left behind.
void check_rejected(const std::string& args, const std::string& expected) {
  const std::string mesh = scratch("rejected.vtu");
  std::remove(mesh.c_str());
  const Outcome o = run("run --quiet --out " + mesh + " " + args);
  INFO(args << "\nstderr: " << o.err);
  CHECK(o.code == 2);
  CHECK(o.err.find(expected) != std::string::npos);
  CHECK(std::count(o.err.begin(), o.err.end(), '\n') == 1);
  CHECK_FALSE(exists(mesh));
}

}  // namespace

TEST_CASE("the default run writes a VTU that VTK reads back, and a report") {
  const std::string mesh = scratch("default.vtu"), report = scratch("default.json");
  const Outcome o = run("run --quiet --seeds 300 --max-iter 10 --out " + mesh + " --report " + report);
  REQUIRE(o.code == 0);
  CHECK(o.out.find("valid") != std::string::npos);
  const std::string json = slurp(report);
  for (const char* key : {"\"method\"", "\"seeds\"", "\"cells\"", "\"p\"", "\"energy\"", "\"domain_volume\"",
                          "\"cells_volume\"", "\"wall_seconds\"", "\"iterations\"", "\"evaluations\"",
                          "\"threads\"", "\"grad_norm\"", "\"shape_ratio\"", "\"history\"", "\"mean\"", "\"std\"",
                          "\"quality\"", "\"non_orthogonality\"", "\"skewness\"", "\"planarity\"",
                          "\"volume_ratio\"", "\"faces_per_cell\"", "\"G\"", "\"min_face_area\"",
                          "\"min_edge_length\"", "\"cleaning\"", "\"boundary_merge\""})
    CHECK(json.find(key) != std::string::npos);
  cvtmesh::test::require_python_vtk();
  const std::string check = "/usr/bin/python3 " + std::string(CVTMESH_TEST_SCRIPTS) + "/check_vtu.py " + mesh +
                            " --convex --cells 300 --volume 1 --arrays seed_id,volume,energy,shape_ratio,grad_norm,"
                            "non_orthogonality,skewness,planarity,volume_ratio,faces_per_cell,G,min_face_area,min_edge_length";
  CHECK(std::system(check.c_str()) == 0);
}

TEST_CASE("energy prints f_CVT with 17 digits and the gradient per seed") {
  const std::string seeds = write_file("seeds.xyz", "0.2 0.3 0.4\n0.7 0.6 0.5\n0.5 0.2 0.8\n0.3 0.8 0.2\n");
  const std::string grad = scratch("grad.xyz");
  const Outcome a = run("energy --domain cube20 --field radial --p 4 --seeds-in " + seeds + " --gradient-out " + grad);
  REQUIRE(a.code == 0);
  const std::string last = a.out.substr(a.out.rfind(' ') + 1);
  CHECK(std::stod(last) > 0);
  CHECK(last.size() >= 17);
  const std::string g = slurp(grad);
  CHECK(std::count(g.begin(), g.end(), '\n') == 4);
  const Outcome b = run("energy --domain cube20 --field radial --p 4 --seeds-in " + seeds);
  CHECK(a.out == b.out);
}

TEST_CASE("the induced p-norm of eq. (10) by --normalise pnorm, equal to the default max at p = 2") {
  const std::string seeds = write_file("pn_seeds.xyz", "0.2 0.3 0.4\n0.7 0.6 0.5\n0.5 0.2 0.8\n0.3 0.8 0.2\n");
  auto energy_of = [&](const std::string& args) {
    const Outcome o = run("energy --domain cube20 --field radial --seeds-in " + seeds + " " + args);
    REQUIRE(o.code == 0);
    return std::stod(o.out.substr(o.out.rfind(' ') + 1));
  };
  CHECK(energy_of("--p 4 --normalise max") == energy_of("--p 4"));
  // A rotated frame's induced 4-norm exceeds 1, so M and the energy are smaller.
  CHECK(energy_of("--p 4 --normalise pnorm") < energy_of("--p 4"));
  CHECK(energy_of("--p 2 --normalise pnorm") == Approx(energy_of("--p 2")).epsilon(1e-12));
  const Outcome bad = run("energy --domain cube20 --field radial --p 4 --normalise l4 --seeds-in " + seeds);
  CHECK(bad.code == 2);
  CHECK(bad.err.find("normalisation 'l4'") != std::string::npos);
  const Outcome ovt = run("energy --energy ovt --function g1 --normalise pnorm --seeds-in " + seeds);
  CHECK(ovt.code == 2);
  const std::string report = scratch("pn.json");
  const Outcome o = run("run --quiet --domain box --field radial --p 4 --normalise pnorm --seeds 200 --max-iter 5 --out \"\" --report " + report);
  REQUIRE(o.code == 0);
  CHECK(slurp(report).find("\"normalisation\": \"pnorm\"") != std::string::npos);
}

TEST_CASE("field sampling: the radial field by the tetrahedron at the default, by cubature on request") {
  const std::string seeds = write_file("fs_seeds.xyz", "0.2 0.3 0.4\n0.7 0.6 0.5\n0.5 0.2 0.8\n0.3 0.8 0.2\n");
  auto energy_of = [&](const std::string& args) {
    const Outcome o = run("energy --domain cube20 --p 4 --seeds-in " + seeds + " " + args);
    REQUIRE(o.code == 0);
    return std::stod(o.out.substr(o.out.rfind(' ') + 1));
  };
  // radial's density is uniform: auto takes the tetrahedron; periodic's is not.
  CHECK(energy_of("--field radial") == energy_of("--field radial --field-sampling tetrahedron"));
  CHECK(energy_of("--field radial") != energy_of("--field radial --field-sampling cubature"));
  CHECK(energy_of("--field periodic") == energy_of("--field periodic --field-sampling cubature"));
  // levy's density and frame both vary: auto samples its frame once per tetrahedron.
  CHECK(energy_of("--field levy") == energy_of("--field levy --field-sampling frame"));
  CHECK(energy_of("--field levy") != energy_of("--field levy --field-sampling cubature"));
  const Outcome bad = run("energy --domain cube20 --field radial --p 4 --field-sampling point --seeds-in " + seeds);
  CHECK(bad.code == 2);
  CHECK(bad.err.find("field sampling 'point'") != std::string::npos);
  CHECK(run("energy --energy ovt --function g1 --field-sampling cubature --seeds-in " + seeds).code == 2);
  const std::string report = scratch("fs.json");
  const Outcome o = run("run --quiet --domain box --field radial --p 4 --seeds 200 --max-iter 5 --out \"\" --report " + report);
  REQUIRE(o.code == 0);
  CHECK(slurp(report).find("\"field_sampling\": \"tetrahedron\"") != std::string::npos);
}

TEST_CASE("the Levy-Liu baseline: energy and run by --method levy-liu", "[integration]") {
  const std::string seeds = write_file("ll_seeds.xyz", "0.2 0.3 0.4\n0.7 0.6 0.5\n0.5 0.2 0.8\n0.3 0.8 0.2\n");
  // The continuous energy by cubature: four seeds make cells as large as the
  // field's variation, where one sample per tetrahedron is coarse.
  const Outcome exact = run("energy --domain cube20 --field radial --p 4 --field-sampling cubature --seeds-in " + seeds);
  const Outcome ll = run("energy --domain cube20 --field radial --p 4 --method levy-liu --seeds-in " + seeds);
  REQUIRE(exact.code == 0);
  REQUIRE(ll.code == 0);
  const double e_exact = std::stod(exact.out.substr(exact.out.rfind(' ') + 1));
  const double e_ll = std::stod(ll.out.substr(ll.out.rfind(' ') + 1));
  CHECK(e_ll != e_exact);  // M is piecewise constant
  CHECK(std::abs(e_ll - e_exact) <= 0.01 * e_exact);  // on cube20's 48,000 tetrahedra
  const Outcome hier = run("energy --method hierarchical --seeds-in " + seeds);
  CHECK(hier.code == 2);
  CHECK(hier.err.find("--method hierarchical") != std::string::npos);

  const std::string mesh = scratch("ll.vtu"), report = scratch("ll.json");
  const Outcome o = run("run --quiet --domain torus --field periodic --p 4 --seeds 200 --method levy-liu --out " + mesh +
                        " --report " + report);
  REQUIRE(o.code == 0);
  CHECK(o.out.find("levy-liu: 200 cells") != std::string::npos);
  const std::string json = slurp(report);
  CHECK(json.find("\"method\": \"levy-liu\"") != std::string::npos);
  CHECK(json.find("\"status\": \"converged\"") != std::string::npos);
}

TEST_CASE("OVT: energy and run by --energy ovt --function, and its misuses rejected by name", "[integration]") {
  const std::string seeds = write_file("ovt_seeds.xyz", "0.2 0.3 0.4\n0.7 0.6 0.5\n0.5 0.2 0.8\n0.3 0.8 0.2\n");
  const std::string grad = scratch("ovt_grad.xyz");
  const Outcome e = run("energy --energy ovt --function g1 --seeds-in " + seeds + " --gradient-out " + grad);
  REQUIRE(e.code == 0);
  const std::string last = e.out.substr(e.out.rfind(' ') + 1);
  CHECK(last.size() >= 17);
  CHECK(std::stod(last) > 0);
  const std::string g = slurp(grad);
  CHECK(std::count(g.begin(), g.end(), '\n') == 4);
  CHECK(run("energy --energy ovt --function g1 --seeds-in " + seeds).out == e.out);

  const std::string mesh = scratch("ovt.vtu"), report = scratch("ovt.json"), dual = scratch("ovt_dual.vtu");
  const Outcome o = run("run --quiet --energy ovt --function aspect:4 --domain torus --seeds 300 --out " + mesh +
                        " --report " + report + " --dual-out " + dual);
  REQUIRE(o.code == 0);
  const std::string json = slurp(report);
  // Algorithm 1 by default: the sites inserted are in the report.
  CHECK(json.find("\"end\": \"conditions_hold\"") != std::string::npos);
  CHECK(json.find("\"inserted_seeds\": 0") == std::string::npos);
  CHECK(o.out.find("exact: 300 cells") == std::string::npos);
  const Outcome kept = run("run --quiet --energy ovt --function aspect:4 --domain torus --seeds 300 --no-refine --out \"\"");
  CHECK(kept.code == 0);
  CHECK(kept.out.find("exact: 300 cells") != std::string::npos);
  CHECK(json.find("\"energy_model\": \"ovt\"") != std::string::npos);
  CHECK(json.find("\"field\": \"aspect:4\"") != std::string::npos);
  CHECK(json.find("\"status\": \"converged\"") != std::string::npos);
  CHECK(json.find("\"valid\": true") != std::string::npos);
  CHECK(run("check " + mesh).code == 0);
  // The dual triangulation reads back as a tetrahedral VOI (oriented, conforming).
  const Outcome back = run("energy --domain " + dual + " --seeds-in " + seeds);
  INFO(back.err);
  CHECK(back.code == 0);

  check_rejected("--energy ovt", "--energy ovt needs --function");
  check_rejected("--dual-out " + scratch("d.vtu"), "--dual-out is the ovt energy's");
  check_rejected("--function g1", "--function is the ovt energy's");
  check_rejected("--energy ovt --function g9", "unknown convex function 'g9'");
  check_rejected("--energy ovt --function g1 --p 4", "the ovt energy has no power p");
  check_rejected("--energy ovt --function g1 --method levy-liu", "the ovt energy runs with the exact and hierarchical");
  check_rejected("--energy ovt --function g1 --field radial", "--field is the lp-cvt energy's");
  check_rejected("--energy ovt --function g1 --sizing -1", "--sizing must be a positive length");
  check_rejected("--sizing 0.1", "--sizing is the ovt energy's");
  check_rejected("--refine-to 2000", "--refine-to is the ovt energy's");
  check_rejected("--no-refine", "--no-refine is the ovt energy's");
  check_rejected("--energy ovt --function g1 --no-refine --refine-to 2000", "--no-refine and --refine-to exclude each other");
  check_rejected("--energy ovt --function g1 --seeds 500 --refine-to 100", "is below the number to start from");
  check_rejected("--energy power", "--energy must be lp-cvt or ovt");
}

TEST_CASE("Lloyd stays on the Euclidean cells of a uniform anisotropy with --euclidean-lloyd", "[integration]") {
  // At N = 1000 the metric's start ends 4-13% lower over random seeds 1-5 (at
  // N = 300 the two are within the spread of local minima).
  const std::string common = "run --quiet --domain box --field constant --p 4 --seeds 1000 --out \"\" --seeds-out ";
  const std::string metric = scratch("metric.xyz"), euclidean = scratch("euclidean.xyz");
  const Outcome a = run(common + metric), b = run(common + euclidean + " --euclidean-lloyd");
  REQUIRE(a.code == 0);
  REQUIRE(b.code == 0);
  CHECK(slurp(metric) != slurp(euclidean));
  auto energy = [](const Outcome& o) { return std::stod(o.out.substr(o.out.find("energy ") + 7)); };
  CHECK(energy(a) < energy(b));
}

TEST_CASE("bad input exits with code 2 and one clear line") {
  check_rejected("--domain /tmp/cvtmesh_no_such_file.mesh", "cannot open");
  check_rejected("--domain " + write_file("bad.mesh", "MeshVersionFormatted 1\nDimension 3\nVertices\n2\n0 0 0 0\n"),
                 "bad.mesh:4: the number of vertices 2 is more than the file holds");
  write_file("inv.node", "4 3 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n");
  check_rejected("--domain " + write_file("inv.ele", "1 4 0\n1 1 3 2 4\n"), "tetrahedron 1 is inverted");
  write_file("open.node", "6 3 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n5 0 -1 0\n6 0 0 -1\n");
  check_rejected("--domain " + write_file("open.ele", "2 4 0\n1 1 2 3 4\n2 1 2 5 6\n"), "closed manifold");
  check_rejected("--p 3", "even");
  check_rejected("--p 0", "even");
  check_rejected("--seeds 0", "at least 1");
  check_rejected("--seeds 999999999", "exceeds");
  check_rejected("--field nope", "unknown field");
  check_rejected("--case nope", "unknown case");
  check_rejected("--method nope", "unknown method");
  check_rejected("--method hierarchical --merge-band -1", "merge band");
  check_rejected("--frobnicate 3", "frobnicate");
  check_rejected("--boundary-skewness -1", "boundary skewness limit");
  check_rejected("--boundary-skewness 2 --feature-angle 95", "feature angle");
  check_rejected("--boundary-skewness 2 --sliver-face 0.01", "cannot be combined");
  check_rejected("--seeds-in " + write_file("bad.xyz", "0 0 0\n1 x 2\n"), "bad.xyz:2");
  check_rejected("--domain strata:2 --seeds-per-region 10,20", "2 counts for the 3 regions");
  check_rejected("--domain strata:2 --seeds-per-region 1:10,2:x,3:5", "'x' is not a number of seeds");
  check_rejected("--domain strata:2 --seeds-per-region 1:10,2:10", "region 3 of the VOI has no seed count");
  check_rejected("--domain strata:2 --seeds-per-region 1:10,1:10,3:5", "region 1 given twice");
  check_rejected("--domain strata:2 --seeds-per-region 1:10,20,3:5", "with its region id, or none");
  check_rejected("--domain strata:2 --seeds-per-region 0", "'0' is not a number of seeds");
  check_rejected("--domain strata:0", "whole number in 1..100");
  check_rejected("--case test3 --domain strata:2 --seeds-per-region 5 --seeds-in " +
                     write_file("three.xyz", "1 1 0.1\n1 1 0.5\n1 1 0.9\n"),
                 "initial seeds cannot be combined with seeds per region");
  // Outputs that cannot be written are refused before the run.
  check_rejected("--report /nonexistent-dir/r.json", "--report /nonexistent-dir/r.json: the directory");
  check_rejected("--openfoam /nonexistent-dir/case", "does not exist or is not writable");
}

TEST_CASE("--help documents every option") {
  const Outcome o = run("run --help");
  CHECK(o.code == 0);
  for (const char* opt : {"--case", "--domain", "--field", "--seeds", "--p", "--method", "--threads", "--seed",
                          "--max-iter", "--out", "--report", "--seeds-out", "--quiet", "--boundary-skewness",
                          "--feature-angle", "--no-quality", "--write-invalid", "--energy", "--function", "--sizing", "--dual-out", "--refine-to", "--no-refine", "--seeds-per-region", "--merge-band", "test5-constant", "BD", "test3", "strata", "well"})
    CHECK(o.out.find(opt) != std::string::npos);
}

TEST_CASE("check accepts the meshes run writes (binary and ASCII VTU, ASCII and binary OpenFOAM) and exits 0", "[integration]") {
  const std::string mesh = scratch("check.vtu"), foam = scratch("check_foam"), bin = scratch("check_bin"),
                    report = scratch("check.json"), ascii = scratch("check_ascii.vtu");
  // Planar boundary faces (no merge, which --openfoam does by default), so
  // that the cells' volume is the VOI's to the check's tolerance.
  const std::string common = "run --quiet --domain torus --seeds 200 --max-iter 5 --boundary-skewness 0 ";
  REQUIRE(run(common + "--out " + mesh + " --openfoam " + foam).code == 0);
  REQUIRE(run(common + "--out " + ascii + " --ascii --openfoam " + bin + " --openfoam-binary").code == 0);
  CHECK(slurp(mesh).find("<AppendedData encoding=\"raw\">") != std::string::npos);
  CHECK(slurp(ascii).find("format=\"ascii\"") != std::string::npos);
  for (const std::string& path : {mesh, ascii, foam, bin + "/constant/polyMesh"}) {
    const Outcome o = run("check " + path + " --volume 3.0689409793422278 --report " + report);
    INFO(path << "\n" << o.out << o.err);
    CHECK(o.code == 0);
    CHECK(o.out.find("\nvalid") != std::string::npos);
    CHECK(o.out.find("skewness") != std::string::npos);
    CHECK(slurp(report).find("\"valid\": true") != std::string::npos);
  }
  // The wrong volume fails; so does a welded mesh, whose faces are no longer planar.
  CHECK(run("check " + mesh + " --volume 3.0").code == 1);
  REQUIRE(run(common + "--out " + mesh + " --sliver-face 0.005 --tiny-edge 0.02").code == 0);
  const Outcome welded = run("check " + mesh);
  CHECK(welded.code == 1);
  CHECK(welded.out.find("planar inner faces   NO") != std::string::npos);
  CHECK(run("check " + mesh + " --tolerance 0.1").code == 0);
}

using cvtmesh::test::box_faces;
using cvtmesh::test::polyhedra_vtu;

TEST_CASE("check finds non-conforming, wrongly oriented and open meshes and exits 1") {
  // Points of a 3 x 3 x 2 grid (x, y in 0..2, z in 0..1), in half units.
  std::vector<std::array<double, 3>> pts;
  for (int z = 0; z < 2; ++z)
    for (int y = 0; y < 3; ++y)
      for (int x = 0; x < 3; ++x) pts.push_back({0.5 * x, 0.5 * y, 1.0 * z});
  auto pid = [](int x, int y, int z) { return x + 3 * y + 9 * z; };
  // Two conforming boxes side by side, over the 3 x 2 x 2 points they use: valid.
  std::vector<std::array<double, 3>> corners;
  for (int z = 0; z < 2; ++z)
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 3; ++x) corners.push_back({0.5 * x, 1.0 * y, 1.0 * z});
  auto cid = [](int x, int y, int z) { return x + 3 * (y / 2) + 6 * z; };
  CHECK(run("check " + write_file("two.vtu", polyhedra_vtu(corners, {box_faces(cid, 0, 1, 0, 2),
                                                                     box_faces(cid, 1, 2, 0, 2)}))).code == 0);
  // The same boxes over all the grid's points: the six at y = 0.5 are used by
  // no face, which OpenFOAM's checkMesh fails too.
  const auto left = box_faces(pid, 0, 1, 0, 2), right = box_faces(pid, 1, 2, 0, 2);
  const Outcome unused = run("check " + write_file("unused.vtu", polyhedra_vtu(pts, {left, right})));
  CHECK(unused.code == 1);
  CHECK(unused.out.find("6 points are used by no face") != std::string::npos);
  // The right box split in two along y: the left box's face x = 0.5 meets two
  // faces, a hanging interface: the boundary is not watertight.
  const auto low = box_faces(pid, 1, 2, 0, 1), high = box_faces(pid, 1, 2, 1, 2);
  const Outcome hanging = run("check " + write_file("hanging.vtu", polyhedra_vtu(pts, {left, low, high})));
  CHECK(hanging.code == 1);
  CHECK(hanging.out.find("watertight           NO") != std::string::npos);
  // A face of the right box turned inwards: the shared face has the same orientation in both cells.
  auto flipped = right;
  std::reverse(flipped[4].begin(), flipped[4].end());
  const Outcome wrong = run("check " + write_file("flipped.vtu", polyhedra_vtu(pts, {left, flipped})));
  CHECK(wrong.code == 1);
  CHECK(wrong.out.find("same orientation") != std::string::npos);
  // A missing face: the cell is open.
  auto open = right;
  open.pop_back();
  open.pop_back();
  CHECK(run("check " + write_file("open.vtu", polyhedra_vtu(pts, {left, open}))).code == 1);
  // Malformed input is a usage error: exit 2.
  const Outcome bad = run("check " + write_file("bad.vtu", "<VTKFile type=\"UnstructuredGrid\">\n<Piece NumberOfPoints=\"x\">"));
  CHECK(bad.code == 2);
  CHECK(bad.err.find("bad.vtu:2: expected NumberOfPoints") != std::string::npos);
  CHECK(run("check /nonexistent.vtu").code == 2);
}

TEST_CASE("seeds on a lattice over the torus's bounding box give a valid mesh, from seeds moved off the degeneracy") {
  // A 14 x 14 x 4 lattice, not optimised: lattice planes graze the VOI's
  // tetrahedra, and a face that tapers to a Voronoi vertex on a VOI face lost
  // its corner (two cells open) until such vertices were kept (build_mesh).
  std::ostringstream lattice;
  for (int i = 0; i < 14; ++i)
    for (int j = 0; j < 14; ++j)
      for (int k = 0; k < 4; ++k)
        lattice << -1.4 + 2.8 * i / 13 << ' ' << -1.4 + 2.8 * j / 13 << ' ' << -0.4 + 0.8 * k / 3 << '\n';
  const std::string seeds = write_file("torus_lattice.txt", lattice.str());
  const std::string mesh = scratch("torus_lattice.vtu"), report = scratch("torus_lattice.json");
  const Outcome o = run("run --quiet --domain torus --seeds 784 --seeds-in " + seeds +
                        " --max-iter 0 --lloyd-iter 0 --out " + mesh + " --report " + report);
  INFO(o.err);
  CHECK(o.code == 0);
  CHECK(o.err.empty());
  CHECK(slurp(report).find("\"valid\": true") != std::string::npos);
  CHECK(slurp(report).find("\"seed_perturbation\": 0.0,") == std::string::npos);
  CHECK(run("check " + mesh + " --volume 3.0689409793421611").code == 0);
}

TEST_CASE("a run that cannot fit in memory is refused up front with its estimate") {
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  long long kb = 0;
  while (meminfo >> key && key != "MemAvailable:") meminfo.ignore(1 << 10, '\n');
  meminfo >> kb;
  // 50,000,000 seeds need about 190 GiB: refused on any machine with less.
  if (kb <= 0 || kb > 150LL * 1024 * 1024) {
    WARN("MemAvailable unknown or above 150 GiB: the refusal is not exercised here");
    return;
  }
  check_rejected("--seeds 50000000", "needs about");
  check_rejected("--seeds 50000000 --method hierarchical", "are available; use fewer seeds");
}

TEST_CASE("progress goes to stderr as plain lines when it is not a terminal, and --quiet silences it") {
  const std::string common = "run --seeds 300 --p 4 --out \"\" ";
  const Outcome exact = run(common);
  REQUIRE(exact.code == 0);
  CHECK(exact.err.find("descent p=2  iter    1") != std::string::npos);
  CHECK(exact.err.find("descent p=4") != std::string::npos);
  CHECK(exact.err.find('\r') == std::string::npos);  // no in-place rewriting off a terminal
  const Outcome hier = run("run --seeds 600 --p 4 --out \"\" --method hierarchical --leaf-seeds 100 --depth 3");
  REQUIRE(hier.code == 0);
  // One line per leaf and merge: 4 leaves and 3 merges at depth 2.
  CHECK(std::count(hier.err.begin(), hier.err.end(), '\n') == 7);
  CHECK(hier.err.find("leaves 1/4  merges 0/3  leaf energy") != std::string::npos);
  CHECK(hier.err.find("leaves 4/4  merges 3/3  merge energy") != std::string::npos);
  CHECK(hier.err.find("s left") != std::string::npos);
  CHECK(run(common + "--quiet").err.empty());
}

TEST_CASE("Test 3 (--case test3): the strata meshed region by region, with cellZones, the region array and a report per region") {
  const std::string mesh = scratch("test3.vtu"), report = scratch("test3.json"), foam = scratch("test3_foam");
  const std::string args = "run --quiet --case test3 --domain strata:2 --seeds-per-region 1:60,2:40,3:50 --max-iter 10 ";
  const Outcome o = run(args + "--out " + mesh + " --report " + report);
  INFO(o.err);
  REQUIRE(o.code == 0);
  const std::string json = slurp(report);
  for (const char* key : {"\"regions\"", "\"region\": 1", "\"region\": 3", "\"seeds\": 40", "\"interface_faces_merged\""})
    CHECK(json.find(key) != std::string::npos);
  const Outcome c = run("check " + mesh + " --volume 4");
  INFO(c.out);
  CHECK(c.code == 0);
  // The OpenFOAM case (interface faces merged where skewed, as for the boundary).
  REQUIRE(run(args + "--out '' --openfoam " + foam).code == 0);
  const std::string zones = slurp(foam + "/constant/polyMesh/cellZones");
  for (const char* zone : {"region1", "region2", "region3", "cellZone"}) CHECK(zones.find(zone) != std::string::npos);
  cvtmesh::test::require_python_vtk();
  const std::string check = "/usr/bin/python3 " + std::string(CVTMESH_TEST_SCRIPTS) + "/check_vtu.py " + mesh +
                            " --cells 150 --volume 4 --arrays seed_id,region,volume";
  CHECK(std::system(check.c_str()) == 0);
}
