#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <random>

#include "cvtmesh/engine/builtin_domains.hpp"
#include "cvtmesh/engine/energy.hpp"
#include "cvtmesh/engine/error.hpp"
#include "cvtmesh/engine/metric_lloyd.hpp"
#include "cvtmesh/engine/sampling.hpp"

using namespace cvtmesh;

namespace {

// The centroids of the cells of seeds in the metric G, by brute force on a
// grid of n^3 midpoints over the region's bounding box (points outside the
// VOI dropped): each point goes to the seed nearest in G.
std::vector<Vec3> grid_centroids(const Region& region, const std::vector<Vec3>& seeds, const Mat3& G, int n) {
  std::vector<Vec3> sum(seeds.size(), Vec3::Zero());
  std::vector<double> count(seeds.size(), 0);
  const Vec3 side = region.box.hi - region.box.lo;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const Vec3 y = region.box.lo + Vec3((i + 0.5) / n, (j + 0.5) / n, (k + 0.5) / n).cwiseProduct(side);
        if (!region.is_box() && region.domain->locate(y) < 0) continue;
        std::size_t best = 0;
        double best_d = HUGE_VAL;
        for (std::size_t s = 0; s < seeds.size(); ++s) {
          const Vec3 d = y - seeds[s];
          const double dist = d.dot(G * d);
          if (dist < best_d) best_d = dist, best = s;
        }
        sum[best] += y;
        count[best] += 1;
      }
  for (std::size_t s = 0; s < seeds.size(); ++s) sum[s] /= count[s];
  return sum;
}

double worst_distance(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double worst = 0;
  for (std::size_t s = 0; s < a.size(); ++s) worst = std::max(worst, (a[s] - b[s]).norm());
  return worst;
}

}  // namespace

TEST_CASE("Lloyd in a metric moves every seed to the centroid of its cell in that metric") {
  const Mat3 R = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  const Mat3 stretch = Vec3(0.5, 1, 1.6).asDiagonal();
  const Domain torus = make_torus(1, 0.35);
  struct Case {
    const char* name;
    Region region;
    Mat3 M;
  };
  const Box unit{Vec3::Zero(), Vec3::Ones()};
  const Case cases[] = {
      {"box, axis-aligned metric (a box again)", Region::of_box(unit), stretch},
      {"box, rotated metric (six tetrahedra)", Region::of_box(unit), stretch * R},
      {"torus, rotated metric", Region::voi(torus), stretch * R},
  };
  for (const Case& c : cases) {
    SECTION(c.name) {
      const Mat3 G = c.M.transpose() * c.M;
      const auto L = metric_root(G);
      REQUIRE(L);
      CHECK(L->determinant() == Approx(1).epsilon(1e-12));
      // Its metric is G up to the scale that det L = 1 removes.
      CHECK((L->transpose() * *L - G / std::cbrt(G.determinant())).norm() < 1e-12);
      std::unique_ptr<Domain> storage;
      const Region mapped = map_region(c.region, *L, storage);
      CHECK(mapped.volume() == Approx(c.region.volume()).epsilon(1e-12));
      CHECK(mapped.is_box() == (c.region.is_box() && c.M.isDiagonal()));

      const Field uniform = Field::uniform("metric", c.M);
      const LpModel model(uniform);
      const Domain* voi = c.region.domain;
      const std::vector<Vec3> start =
          voi ? sample_seeds(*voi, uniform, 40, 5) : sample_seeds(unit, uniform, 40, 5);
      SolverOptions one;
      one.lloyd_iterations = 1;
      auto ignore = [](const IterationRecord&) { return true; };
      std::vector<Vec3> in_metric = start, euclidean = start;
      lloyd_in_metric(in_metric, c.region, *L, *model.lloyd(), one, 0, ignore);
      lloyd(euclidean, c.region, *model.lloyd(), one, 0, ignore);

      const std::vector<Vec3> expected = grid_centroids(c.region, start, G, 90);
      const double h = std::cbrt(c.region.volume() / start.size());
      INFO("metric: " << worst_distance(in_metric, expected) / h << " h, euclidean: "
                      << worst_distance(euclidean, expected) / h << " h");
      CHECK(worst_distance(in_metric, expected) < 0.01 * h);
      // The test tells the metrics apart: Euclidean centroids are far off.
      CHECK(worst_distance(euclidean, expected) > 0.1 * h);
    }
  }
}

TEST_CASE("an isotropic or varying field has no Lloyd metric, and extreme stretches are clamped") {
  const Domain cube = make_cube_grid(3);
  CHECK_FALSE(metric_root(2.5 * Mat3::Identity()));
  CHECK_THROWS_AS(metric_root(Vec3(1, 0, 2).asDiagonal().toDenseMatrix()), InputError);
  // A 1e6 stretch is clamped to 100, keeping its direction (the mapped VOI stays measurable).
  const auto needle = metric_root(Vec3(1e12, 1, 1).asDiagonal().toDenseMatrix());
  REQUIRE(needle);
  CHECK((*needle)(0, 0) / (*needle)(1, 1) == Approx(100));
  CHECK(needle->determinant() == Approx(1));
  const Field iso = make_field("iso", cube), radial = make_field("radial", cube), constant = make_field("constant", cube);
  const Region region = Region::voi(cube);
  CHECK_FALSE(LpModel(iso).lloyd_metric(region));
  CHECK_FALSE(LpModel(radial).lloyd_metric(region));
  CHECK(LpModel(constant).lloyd_metric(region));
}

TEST_CASE("with a uniform anisotropy, Lloyd in its metric starts the descent lower and it ends lower") {
  const Domain cube = make_cube_grid(4);
  const Field field = make_field("constant", cube);
  const Region region = Region::voi(cube);
  const auto start = sample_seeds(cube, field, 400, 3);
  SolverOptions opt;
  opt.p = 4;
  const SolveResult in_metric = optimise(start, region, field, opt);
  opt.lloyd_in_metric = false;
  const SolveResult euclidean = optimise(start, region, field, opt);
  REQUIRE(in_metric.status == Termination::Converged);
  REQUIRE(euclidean.status == Termination::Converged);
  const auto final_energy = [](const SolveResult& r) { return r.history.back().energy; };
  INFO("metric " << final_energy(in_metric) << ", euclidean " << final_energy(euclidean));
  CHECK(final_energy(in_metric) < 0.97 * final_energy(euclidean));
}
