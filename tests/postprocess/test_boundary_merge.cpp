// Merging skewed boundary faces across gentle bends of a faceted surface.
#include <catch2/catch.hpp>
#include <map>
#include <set>

#include "cvtmesh/engine/builtin_domains.hpp"
#include "cvtmesh/engine/error.hpp"
#include "cvtmesh/engine/field.hpp"
#include "cvtmesh/engine/sampling.hpp"
#include "cvtmesh/postprocess/build_mesh.hpp"
#include "cvtmesh/postprocess/cell_geometry.hpp"
#include "cvtmesh/postprocess/mesh_check.hpp"
#include "cvtmesh/postprocess/quality.hpp"

using namespace cvtmesh;

namespace {

// checkMesh's skewness of every boundary face, with the cells' centroids.
std::vector<double> boundary_skewness(const PolyMesh& mesh) {
  const auto moments = all_cell_moments(mesh);
  std::vector<double> out;
  for (int f = 0; f < mesh.face_count(); ++f) {
    if (mesh.neighbour[f] >= 0) continue;
    const int* loop = mesh.face_begin(f);
    const int n = mesh.face_size(f);
    out.push_back(face_skewness(mesh.points, loop, n, loop_centroid(mesh.points, loop, n),
                                loop_area(mesh.points, loop, n), moments[mesh.owner[f]].centroid, nullptr));
  }
  return out;
}

// Internal faces keyed by their two seeds, as point coordinates in loop order.
std::map<std::pair<int, int>, std::vector<Vec3>> inner_faces(const PolyMesh& mesh) {
  std::map<std::pair<int, int>, std::vector<Vec3>> out;
  for (int f = 0; f < mesh.face_count(); ++f) {
    if (mesh.neighbour[f] < 0) continue;
    std::vector<Vec3>& loop = out[{mesh.cell_seed[mesh.owner[f]], mesh.cell_seed[mesh.neighbour[f]]}];
    for (int k = 0; k < mesh.face_size(f); ++k) loop.push_back(mesh.points[mesh.face_begin(f)[k]]);
  }
  return out;
}

}  // namespace

TEST_CASE("merging skewed boundary faces on the torus: inner faces kept, volume accounted, skewness bounded") {
  const Domain torus = make_torus(1.0, 0.4);
  const auto seeds = sample_seeds(torus, make_field("iso", torus), 300, 7);
  const PolyMesh planar = build_mesh(Region::voi(torus), seeds);
  BoundaryMerge merge;
  merge.max_skewness = 2.5;
  const PolyMesh merged = build_mesh(Region::voi(torus), seeds, merge);

  const auto before = boundary_skewness(planar), after = boundary_skewness(merged);
  const auto over = [&](const std::vector<double>& s) { return std::count_if(s.begin(), s.end(), [&](double x) { return x > 2.5; }); };
  INFO("skewed boundary faces: " << over(before) << " before, " << over(after) << " after");
  REQUIRE(over(before) > 20);  // the case needs merging
  CHECK(over(after) <= over(before) / 20);
  CHECK(*std::max_element(after.begin(), after.end()) < 4);  // checkMesh's limit
  CHECK(merged.merged_boundary_faces > 0);
  CHECK(merged.face_count() == planar.face_count() - merged.merged_boundary_faces);
  CHECK(planar.merge_volume == 0);

  // Only boundary faces change: inner faces are the same polygons, point for point.
  CHECK(inner_faces(merged) == inner_faces(planar));
  CHECK(merged.cell_seed == planar.cell_seed);

  // The cells, fanned as finite-volume codes fan them, sum to the VOI's volume
  // plus the recorded change, to rounding; the change is small but not zero.
  const MeshCheck check = check_mesh(merged, torus.volume() + merged.merge_volume);
  for (const auto& p : check.problems) UNSCOPED_INFO(p);
  CHECK(check.valid);
  CHECK(merged.merge_volume != 0);
  CHECK(std::abs(merged.merge_volume) < 5e-3 * torus.volume());

  // Still watertight and convex across inner faces, with planar inner faces.
  const ShapeCheck shape = check_shapes(merged);
  CHECK(shape.open_boundary_edges == 0);
  CHECK(shape.non_convex_cells == 0);
  CHECK(shape.warped_faces == 0);
  CHECK(shape.warped_boundary_faces > 0);
  CHECK(shape.max_boundary_warp < 0.45);  // over sampling seeds 1-10: at most 0.40
  // Each merged face stays within one surface label.
  for (int f = 0; f < merged.face_count(); ++f)
    if (merged.neighbour[f] < 0) CHECK(merged.face_label[f] == 0);
}

// The unit cube grid without its corner x, y > 1/2: a non-convex L-shape,
// meshed through the general path, with 90 and 270 degree edges only.
Domain l_shape() {
  const Domain grid = make_cube_grid(4);
  std::vector<std::array<int, 4>> tets;
  for (int t = 0; t < static_cast<int>(grid.tets().size()); ++t) {
    Vec3 c = Vec3::Zero();
    for (const Vec3& p : grid.tet_corners(t)) c += p / 4;
    if (!(c.x() > 0.5 && c.y() > 0.5)) tets.push_back(grid.tets()[t]);
  }
  return Domain("L-shape", grid.points(), tets);
}

TEST_CASE("no merge across sharp edges: an L-shaped block keeps its planar faces") {
  const Domain block = l_shape();
  REQUIRE(!block.is_convex());
  const auto seeds = sample_seeds(block, make_field("iso", block), 200, 3);
  BoundaryMerge merge;
  merge.max_skewness = 0.5;  // many boundary faces exceed it, but every bend is 90 degrees or more
  const PolyMesh merged = build_mesh(Region::voi(block), seeds, merge);
  const PolyMesh planar = build_mesh(Region::voi(block), seeds);
  const auto skew = boundary_skewness(planar);
  REQUIRE(std::count_if(skew.begin(), skew.end(), [](double x) { return x > 0.5; }) > 0);
  CHECK(merged.merged_boundary_faces == 0);
  CHECK(merged.face_points == planar.face_points);
  CHECK(check_mesh(merged, block.volume()).valid);
}

TEST_CASE("boundary merge options are validated") {
  const Domain cube = make_cube_grid(2);
  const std::vector<Vec3> seeds = {Vec3(0.5, 0.5, 0.5)};
  BoundaryMerge m;
  m.max_skewness = -1;
  CHECK_THROWS_AS(build_mesh(Region::voi(cube), seeds, m), InputError);
  m.max_skewness = 2;
  m.feature_angle = 90;
  CHECK_THROWS_AS(build_mesh(Region::voi(cube), seeds, m), InputError);
  m.feature_angle = std::nan("");
  CHECK_THROWS_AS(build_mesh(Region::voi(cube), seeds, m), InputError);
}
