// Lloyd's warm start in a constant metric G = L^T L.
//
// An anisotropic M stretches the optimal cells, but Lloyd's iteration on the
// Euclidean Voronoi diagram packs the seeds isotropically, and the descent
// that follows then spends hundreds of iterations on a slow collective
// rearrangement towards the stretched packing (and may stop above it). Lloyd's
// iteration is affine-covariant: in the space y' = L y the Voronoi cells of
// the metric G are Euclidean and centroids map to centroids, so Lloyd runs
// there, on the mapped region, and its seeds are mapped back.
#pragma once
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "cvtmesh/engine/descent.hpp"
#include "cvtmesh/engine/field.hpp"

namespace cvtmesh {

/// L Omega as a region: a box stays a box under a diagonal L, otherwise its
/// six Kuhn tetrahedra (or the VOI's tetrahedra) are mapped; `storage` owns
/// the mapped domain. L must have a positive determinant.
Region map_region(const Region& region, const Mat3& L, std::unique_ptr<Domain>& storage);

/// Lloyd iterations (see lloyd) on the seeds L x_i in L Omega, then mapped
/// back by L^-1; density is integrated over the mapped region (EnergyModel::lloyd_metric).
/// The records carry the mapped space's energy and displacements.
StageResult lloyd_in_metric(std::vector<Vec3>& seeds, const Region& region, const Mat3& L,
                            const CellEnergy& density, const SolverOptions& options, double step_tolerance,
                            const std::function<bool(const IterationRecord&)>& record);

/// The symmetric root of G scaled to determinant 1, its eigenvalues clamped
/// to within a ratio of 100, or nullopt when G is a multiple of the identity
/// (to 1e-12) and Lloyd needs no metric.
std::optional<Mat3> metric_root(const Mat3& G);

/// A uniform field's metric root (metric_root of M^T M); nullopt for a varying field.
std::optional<Mat3> uniform_metric(const Field& field);

}  // namespace cvtmesh
