#include <catch2/catch.hpp>
#include <set>

#include "cvtmesh/engine/builtin_domains.hpp"
#include "cvtmesh/engine/field.hpp"
#include "cvtmesh/engine/sampling.hpp"
#include "cvtmesh/postprocess/boundary_facets.hpp"
#include "cvtmesh/postprocess/build_mesh.hpp"
#include "cvtmesh/postprocess/cell_geometry.hpp"
#include "cvtmesh/postprocess/clean_mesh.hpp"
#include "cvtmesh/postprocess/mesh_check.hpp"
#include "cvtmesh/postprocess/quality.hpp"

using namespace cvtmesh;

namespace {

const QualityStat& stat(const Quality& q, const std::string& name) {
  for (const QualityStat& s : q.stats)
    if (s.name == name) return s;
  FAIL("no statistic " << name);
  return q.stats.front();
}

const std::vector<double>& cell_values(const Quality& q, const std::string& name) {
  for (const CellArray& a : q.cell_data)
    if (a.name == name) return a.value;
  FAIL("no cell array " << name);
  return q.cell_data.front().value;
}

// Seeds at the centres of an n^3 grid of cubes in the unit box.
std::vector<Vec3> cube_lattice(int n) {
  std::vector<Vec3> s;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) s.emplace_back((i + 0.5) / n, (j + 0.5) / n, (k + 0.5) / n);
  return s;
}

}  // namespace

TEST_CASE("cubic cells: G = 1/12, no skewness, no non-orthogonality, six faces") {
  const Box unit{Vec3::Zero(), Vec3::Ones()};
  const std::vector<Vec3> seeds = cube_lattice(4);
  const PolyMesh mesh = build_mesh(Region::of_box(unit), seeds);
  const Quality q = assess_quality(mesh, seeds);
  CHECK(stat(q, "G").min == Approx(1.0 / 12).epsilon(1e-12));
  CHECK(stat(q, "G").max == Approx(1.0 / 12).epsilon(1e-12));
  CHECK(stat(q, "non_orthogonality").max == Approx(0).margin(1e-6));
  CHECK(stat(q, "non_orthogonality_centres").max == Approx(0).margin(1e-6));
  CHECK(stat(q, "skewness").max == Approx(0).margin(1e-9));
  CHECK(stat(q, "planarity").max == Approx(0).margin(1e-12));
  CHECK(stat(q, "volume_ratio").max == Approx(1).epsilon(1e-12));
  CHECK(stat(q, "faces_per_cell").min == 6);
  CHECK(stat(q, "faces_per_cell").max == 6);
  CHECK(stat(q, "min_face_area").min == Approx(1).epsilon(1e-12));
  CHECK(stat(q, "min_edge_length").max == Approx(1).epsilon(1e-12));
}

TEST_CASE("BCC cells are truncated octahedra: G = 0.0785433, 14 faces") {
  // Integer points and cube centres of a 6^3 lattice; cells away from the
  // box walls are the Voronoi cells of the BCC lattice.
  const int n = 6;
  std::vector<Vec3> seeds;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      for (int k = 0; k <= n; ++k) {
        seeds.emplace_back(i, j, k);
        if (i < n && j < n && k < n) seeds.emplace_back(i + 0.5, j + 0.5, k + 0.5);
      }
  const PolyMesh mesh = build_mesh(Region::of_box(Box{Vec3::Zero(), Vec3::Constant(n)}), seeds);
  const Quality q = assess_quality(mesh, seeds);
  const auto& g = cell_values(q, "G");
  const auto& faces = cell_values(q, "faces_per_cell");
  int inner = 0;
  for (int c = 0; c < mesh.cell_count(); ++c) {
    const Vec3& s = seeds[mesh.cell_seed[c]];
    if (s.minCoeff() < 1.2 || s.maxCoeff() > n - 1.2) continue;
    ++inner;
    CHECK(g[c] == Approx(0.0785433).epsilon(1e-6));
    CHECK(faces[c] == 14);
  }
  CHECK(inner > 50);
}

TEST_CASE("cell moments of a shifted unit cube: volume 1, centroid, second moment 1/4") {
  PolyMesh mesh = build_mesh(Region::of_box(Box{Vec3(2, 3, 4), Vec3(3, 4, 5)}), {Vec3(2.5, 3.5, 4.5)});
  const auto m = all_cell_moments(mesh);
  REQUIRE(m.size() == 1);
  CHECK(m[0].volume == Approx(1).epsilon(1e-14));
  CHECK((m[0].centroid - Vec3(2.5, 3.5, 4.5)).norm() == Approx(0).margin(1e-14));
  CHECK(m[0].second_moment == Approx(0.25).epsilon(1e-14));  // 3 * (1/12)
}

TEST_CASE("merged boundary facets: one face per cell and planar facet of the torus") {
  const Domain torus = make_torus(1.0, 0.4);
  CHECK(BoundaryFacets(torus).count() == 48 * 16);  // the planar quads of its surface
  const auto seeds = sample_seeds(torus, make_field("iso", torus), 300, 11);
  const PolyMesh mesh = build_mesh(Region::voi(torus), seeds);
  std::set<std::pair<int, int>> seen;
  for (int f = 0; f < mesh.face_count(); ++f)
    if (mesh.neighbour[f] < 0) {
      CHECK(mesh.face_plane[f] >= 0);
      CHECK(seen.insert({mesh.owner[f], mesh.face_plane[f]}).second);
    }
  CHECK(check_mesh(mesh, torus.volume()).valid);
}

TEST_CASE("welding slivers and tiny edges keeps the tiling and the boundary") {
  const Domain torus = make_torus(1.0, 0.4);
  const auto seeds = sample_seeds(torus, make_field("iso", torus), 400, 5);
  PolyMesh mesh = build_mesh(Region::voi(torus), seeds);
  const int faces_before = mesh.face_count();
  const Quality before = assess_quality(mesh, seeds);
  CleanOptions opt;
  opt.sliver_face = 0.01;
  opt.tiny_edge = 0.05;
  opt.max_shift = 0.1;
  const CleanReport r = clean_mesh(mesh, opt);
  CHECK(r.edges_welded > 0);
  CHECK(r.faces_welded > 0);
  CHECK(mesh.face_count() == faces_before - r.faces_removed);
  CHECK(r.max_shift <= opt.max_shift + 1e-12);
  const MeshCheck check = check_mesh(mesh, torus.volume());
  for (const auto& p : check.problems) UNSCOPED_INFO(p);
  CHECK(check.valid);  // closed cells, positive volumes, volumes sum to the torus's
  CHECK(mesh.cell_count() == static_cast<int>(seeds.size()));
  const Quality after = assess_quality(mesh, seeds);
  CHECK(stat(after, "min_edge_length").mean > stat(before, "min_edge_length").mean);
  // Welding moves points by at most max_shift: faces stay nearly planar (over
  // sampling seeds 1-10 the largest planarity is 0.13).
  CHECK(stat(after, "planarity").max < 0.15);
  // Every internal face is shared by two cells with opposite orientation (the
  // closed-cell check) and every point is used.
  std::vector<char> used(mesh.points.size(), 0);
  for (int p : mesh.face_points) used[p] = 1;
  CHECK(std::count(used.begin(), used.end(), 0) == 0);
}

TEST_CASE("welding is off at zero thresholds and leaves the mesh untouched") {
  const Domain torus = make_torus(1.0, 0.4);
  const auto seeds = sample_seeds(torus, make_field("iso", torus), 200, 3);
  PolyMesh mesh = build_mesh(Region::voi(torus), seeds);
  const PolyMesh copy = mesh;
  const CleanReport r = clean_mesh(mesh, CleanOptions{});
  CHECK(r.edges_welded + r.faces_welded + r.rejected == 0);
  CHECK(mesh.points == copy.points);
  CHECK(mesh.face_points == copy.face_points);
}
