#include "cvtmesh/engine/metric_lloyd.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <optional>

#include "cvtmesh/engine/builtin_domains.hpp"
#include "cvtmesh/engine/error.hpp"

namespace cvtmesh {

Region map_region(const Region& region, const Mat3& L, std::unique_ptr<Domain>& storage) {
  if (!(L.determinant() > 0)) throw InputError("a Lloyd metric's root must have a positive determinant");
  if (region.is_box() && L.isDiagonal(1e-14)) {
    const Vec3 d = L.diagonal();
    return Region::of_box(Box{region.box.lo.cwiseProduct(d), region.box.hi.cwiseProduct(d)});
  }
  // A box in tetrahedra (one cube of six, unless it is flat): mapped, a parallelepiped.
  std::optional<Domain> box_tets;
  if (region.is_box()) box_tets.emplace(make_box(region.box, 6));
  const Domain& source = box_tets ? *box_tets : *region.domain;
  std::vector<Vec3> points;
  points.reserve(source.points().size());
  for (const Vec3& y : source.points()) points.push_back(L * y);
  storage = std::make_unique<Domain>(source.source() + " (Lloyd's metric)", std::move(points), source.tets(),
                                     source.tet_region());
  return Region::voi(*storage);
}

StageResult lloyd_in_metric(std::vector<Vec3>& seeds, const Region& region, const Mat3& L,
                            const CellEnergy& density, const SolverOptions& options, double step_tolerance,
                            const std::function<bool(const IterationRecord&)>& record) {
  std::unique_ptr<Domain> storage;
  const Region mapped = map_region(region, L, storage);
  for (Vec3& x : seeds) x = L * x;
  StageResult result = lloyd(seeds, mapped, density, options, step_tolerance, record);
  const Mat3 back = L.inverse();
  for (Vec3& x : seeds) x = back * x;
  return result;
}

std::optional<Mat3> metric_root(const Mat3& G) {
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(0.5 * (G + G.transpose()));
  const Vec3 lambda = eig.eigenvalues();
  if (!(lambda.minCoeff() > 0) || !lambda.allFinite()) throw InputError("a Lloyd metric must be positive definite");
  if (lambda.maxCoeff() - lambda.minCoeff() <= 1e-12 * lambda.maxCoeff()) return std::nullopt;
  // Stretches beyond kMaxStretch are clamped: Lloyd's start only needs the
  // direction of the stretch, and the VOI mapped farther becomes too thin for
  // its tetrahedra to be told from degenerate ones.
  constexpr double kMaxStretch = 100;
  Vec3 root = lambda.cwiseSqrt();
  root = root.cwiseMax(root.maxCoeff() / kMaxStretch);
  root /= std::cbrt(root.prod());
  return Mat3(eig.eigenvectors() * root.asDiagonal() * eig.eigenvectors().transpose());
}

std::optional<Mat3> uniform_metric(const Field& field) {
  if (field.varies()) return std::nullopt;
  const Mat3 M = field.sample(Vec3::Zero(), 2).M;
  return metric_root(M.transpose() * M);
}

}  // namespace cvtmesh
