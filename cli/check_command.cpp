// cvtmesh check: validate a mesh file and print its quality.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "output_files.hpp"
#include "cvtmesh/cvtmesh.hpp"
#include "cvtmesh/io/polymesh_io.hpp"
#include "cvtmesh/postprocess/mesh_check.hpp"

namespace cvtmesh::cli {

namespace {

struct CheckArgs {
  std::string path, report;
  double volume = -1, tolerance = 1e-8;
};

// Exit 0 only when the mesh is valid: conforming, closed cells that tile a
// watertight boundary, convex cells with planar inner faces (and the volume, if
// given). Warped boundary faces are reported, not failed: merging across bends
// of a curved surface makes them on purpose.
int check(const CheckArgs& a) {
  std::vector<std::string> problems;
  const PolyMesh mesh = read_polymesh(a.path, problems);
  if (mesh.cell_count() == 0) throw InputError(a.path + ": the mesh has no cells");
  const MeshCheck closed = check_mesh(mesh, a.volume, 1e-9);
  const ShapeCheck shape = check_shapes(mesh, a.tolerance);
  const Quality quality = assess_quality(mesh, {});
  const int boundary = static_cast<int>(std::count(mesh.neighbour.begin(), mesh.neighbour.end(), -1));
  std::printf("%s: %d cells, %d faces (%d on the boundary), %zu points\n", a.path.c_str(), mesh.cell_count(),
              mesh.face_count(), boundary, mesh.points.size());
  std::printf("volume %.17g%s\n", closed.total_volume,
              a.volume >= 0 ? (" (expected " + std::to_string(a.volume) + ")").c_str() : "");
  auto line = [](const char* what, bool ok, const std::string& detail) {
    std::printf("  %-20s %s%s\n", what, ok ? "yes" : "NO", detail.c_str());
  };
  line("conforming", problems.empty(), "");
  line("closed cells", closed.open_cells == 0 && closed.bad_faces == 0 && closed.inverted_cells == 0,
       closed.open_cells ? " (" + std::to_string(closed.open_cells) + " open)" : "");
  line("watertight", shape.open_boundary_edges == 0, "");
  line("convex cells", shape.non_convex_cells == 0,
       " (across internal faces; largest excess " + std::to_string(shape.max_concavity) + " cell sizes; " +
           std::to_string(shape.concave_boundary_cells) + " cells follow a concave boundary)");
  line("planar inner faces", shape.warped_faces == 0,
       " (largest warp " + std::to_string(shape.max_warp) + " cell sizes)");
  std::printf("  %-20s %d warped (largest warp %g cell sizes; expected only where faces were merged across "
              "bends of a curved surface)\n",
              "boundary faces", shape.warped_boundary_faces, shape.max_boundary_warp);
  std::printf("quality (mean, min, max):\n");
  for (const QualityStat& q : quality.stats)
    std::printf("  %-26s %12.6g %12.6g %12.6g\n", q.name.c_str(), q.mean, q.min, q.max);
  for (const std::string& p : problems) std::printf("  problem: %s\n", p.c_str());
  for (const std::string& p : closed.problems) std::printf("  problem: %s\n", p.c_str());
  for (const std::string& p : shape.problems) std::printf("  problem: %s\n", p.c_str());
  const bool valid = problems.empty() && closed.valid && shape.non_convex_cells == 0 && shape.warped_faces == 0 &&
                     shape.open_boundary_edges == 0;
  if (!a.report.empty()) {
    nlohmann::json j = {{"valid", valid}, {"cells", mesh.cell_count()}, {"volume", closed.total_volume}};
    for (const QualityStat& q : quality.stats) j["quality"][q.name] = {{"mean", q.mean}, {"min", q.min}, {"max", q.max}};
    write_text(a.report, j.dump(2) + "\n");
  }
  std::printf("%s\n", valid ? "valid" : "INVALID");
  return valid ? 0 : 1;
}

}  // namespace

Command add_check_command(CLI::App& app) {
  auto args = std::make_shared<CheckArgs>();
  CheckArgs& ca = *args;
  CLI::App* check_cmd = app.add_subcommand(
      "check", "verify a mesh (VTU or OpenFOAM polyMesh): conformity, closed cells, watertightness, convexity, "
               "planarity; print its quality. Exit 0 only when valid");
  check_cmd->add_option("mesh", ca.path, "a .vtu file, or an OpenFOAM case or polyMesh directory")->required();
  check_cmd->add_option("--volume", ca.volume, "the volume the cells must sum to (relative 1e-9)");
  check_cmd->add_option("--tolerance", ca.tolerance, "convexity and planarity tolerance, relative to the cell size")
      ->capture_default_str();
  check_cmd->add_option("--report", ca.report, "the result as JSON");
  return {check_cmd, [args] { return check(*args); }};
}

}  // namespace cvtmesh::cli
