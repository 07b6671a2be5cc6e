#include "ovt_refinement.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "cvtmesh/engine/evaluation.hpp"
#include "cvtmesh/postprocess/build_mesh.hpp"
#include "cvtmesh/postprocess/mesh_check.hpp"

namespace cvtmesh {

namespace {

const std::vector<double>& array(const OvtQuality& q, const char* name) {
  for (const CellArray& a : q.cell_data)
    if (a.name == name) return a.value;
  throw std::logic_error(std::string("no OVT measure ") + name);
}

}  // namespace

RefinementReport refine_ovt(std::vector<Vec3>& seeds, const Domain& domain, const OvtModel& model,
                            const Field::Scalar& rho, int max_seeds, int max_rounds, int round_iterations) {
  RefinementReport report;
  const Region region = Region::voi(domain);
  SolverOptions lloyd;
  lloyd.lloyd_iterations = round_iterations;
  lloyd.max_iterations = 0;
  lloyd.warm_start_tolerance = 0;  // exactly round_iterations updates, as the paper's rounds
  const auto shape = model.at(2, Derivatives::None, Moments::Second);
  for (int round = 0; round < max_rounds; ++round) {
    seeds = optimise(std::move(seeds), region, model, lloyd).seeds;
    ++report.rounds;
    const PolyMesh mesh = build_mesh(region, seeds, {}, model.power_sites(seeds));
    const MeshCheck check = check_mesh(mesh, -1);
    const OvtQuality q = assess_ovt_quality(mesh, seeds, check.cell_volume, model.function(), domain, rho);
    const std::vector<double>& variation = array(q, "hessian_variation");
    const std::vector<double>& metric_shape = array(q, "metric_shape_ratio");
    const std::vector<double>& volume = array(q, "modified_volume");
    const double smallest = *std::min_element(volume.begin(), volume.end());
    // How far each cell is beyond its worst condition (> 1: it offends).
    std::vector<std::pair<double, int>> offenders;
    for (int c = 0; c < mesh.cell_count(); ++c) {
      const double worst = std::max({variation[c] / OvtQuality::gamma, metric_shape[c] / OvtQuality::beta0,
                                     volume[c] / (OvtQuality::beta1 * smallest)});
      if (worst > 1) offenders.emplace_back(-worst, mesh.cell_seed[c]);
    }
    report.conditions_hold = offenders.empty();
    const int room = max_seeds - static_cast<int>(seeds.size());
    if (offenders.empty() || room <= 0) break;
    std::sort(offenders.begin(), offenders.end());
    if (static_cast<int>(offenders.size()) > room) offenders.resize(room);
    // The new site: half a standard deviation from the seed along the cell's
    // longest axis, so that the next round's Lloyd iterations split the cell.
    const Evaluation ev = evaluate(region, *shape, seeds);
    const int before = static_cast<int>(seeds.size());
    for (const auto& [badness, i] : offenders) {
      const Eigen::SelfAdjointEigenSolver<Mat3> eig(ev.cell[i].covariance);
      const Vec3 axis = eig.eigenvectors().col(2) * std::sqrt(std::max(eig.eigenvalues()[2], 0.0));
      for (const Vec3& y : {Vec3(seeds[i] + 0.5 * axis), Vec3(seeds[i] - 0.5 * axis)})
        if (domain.locate(y) >= 0) {  // a boundary cell's other side may be outside the VOI
          seeds.push_back(y);
          break;
        }
    }
    report.inserted += static_cast<int>(seeds.size()) - before;
    if (static_cast<int>(seeds.size()) == before) break;
  }
  return report;
}

}  // namespace cvtmesh
