// The command line as a user meets it: exit codes, messages, files.
#include <catch2/catch.hpp>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace {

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
  // Per process: CTest runs test cases concurrently.
  const std::string tag = std::to_string(::getpid());
  const std::string out = "/tmp/cvtmesh_cli_out" + tag, err = "/tmp/cvtmesh_cli_err" + tag;
  const std::string cmd = std::string(CVTMESH_BIN_DIR) + "/cvtmesh " + args + " >" + out + " 2>" + err;
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

bool exists(const std::string& path) { return std::ifstream(path).good(); }

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = "/tmp/cvtmesh_cli_" + std::to_string(::getpid()) + "_" + name;
  std::ofstream(path) << text;
  return path;
}

// One line on stderr, exit code 2, no output file left behind.
void check_rejected(const std::string& args, const std::string& expected) {
  const std::string mesh = "/tmp/cvtmesh_cli_rejected" + std::to_string(::getpid()) + ".vtu";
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
  const std::string tag = std::to_string(::getpid());
  const std::string mesh = "/tmp/cvtmesh_cli_default" + tag + ".vtu", report = "/tmp/cvtmesh_cli_default" + tag + ".json";
  const Outcome o = run("run --quiet --seeds 300 --max-iter 10 --out " + mesh + " --report " + report);
  REQUIRE(o.code == 0);
  CHECK(o.out.find("valid") != std::string::npos);
  const std::string json = slurp(report);
  for (const char* key : {"\"method\"", "\"seeds\"", "\"cells\"", "\"p\"", "\"energy\"", "\"domain_volume\"",
                          "\"cells_volume\"", "\"wall_seconds\"", "\"iterations\"", "\"evaluations\"",
                          "\"threads\"", "\"grad_norm\"", "\"shape_ratio\"", "\"history\"", "\"mean\"", "\"std\""})
    CHECK(json.find(key) != std::string::npos);
  const std::string check = "/usr/bin/python3 " + std::string(CVTMESH_TEST_SCRIPTS) + "/check_vtu.py " + mesh +
                            " --convex --cells 300 --volume 1 --arrays seed_id,volume,energy,shape_ratio,grad_norm";
  CHECK(std::system(check.c_str()) == 0);
}

TEST_CASE("energy prints f_CVT with 17 digits and the gradient per seed") {
  const std::string seeds = write_file("seeds.xyz", "0.2 0.3 0.4\n0.7 0.6 0.5\n0.5 0.2 0.8\n0.3 0.8 0.2\n");
  const std::string grad = "/tmp/cvtmesh_cli_grad" + std::to_string(::getpid()) + ".xyz";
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

TEST_CASE("bad input exits with code 2 and one clear line") {
  check_rejected("--domain /tmp/cvtmesh_no_such_file.mesh", "cannot open");
  check_rejected("--domain " + write_file("bad.mesh", "MeshVersionFormatted 1\nDimension 3\nVertices\n2\n0 0 0 0\n"),
                 "bad.mesh:5: expected a vertex coordinate but the file ended");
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
  check_rejected("--frobnicate 3", "frobnicate");
  check_rejected("--seeds-in " + write_file("bad.xyz", "0 0 0\n1 x 2\n"), "bad.xyz:2");
}

TEST_CASE("--help documents every option") {
  const Outcome o = run("run --help");
  CHECK(o.code == 0);
  for (const char* opt : {"--case", "--domain", "--field", "--seeds", "--p", "--method", "--threads", "--seed",
                          "--max-iter", "--out", "--report", "--seeds-out", "--quiet", "test5-constant", "BD"})
    CHECK(o.out.find(opt) != std::string::npos);
}
