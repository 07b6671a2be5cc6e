// The sampling conditions of an OVT (section 3.3) as per-cell measures, with
// the paper's thresholds, for the report (histograms) and the VTU (cell data).
// Each cell is sampled at its points and its seed (the paper samples the
// nodes of a background mesh inside the cell); H-bar is the mean of Hess f
// over those samples.
// - hessian_variation: max over sample pairs of ||Hess f(x) - Hess f(y)||_F,
//   over the same over the domain's points (condition 2 as the paper tests
//   it, within gamma = 0.05);
// - metric_shape_ratio, eq. (18): the cell's diameter in the metric H-bar
//   over (sqrt(det H-bar) |V|)^(1/3) (condition 3, within beta_0 = 1.6);
// - modified_volume, eq. (19) and (23): (rho^3 det H-bar)^(1/5) |V| over its
//   mean; condition 4 asks max / min within beta_1 = 2.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "cvtmesh/engine/convex_function.hpp"
#include "cvtmesh/engine/domain.hpp"
#include "cvtmesh/postprocess/cell_array.hpp"
#include "cvtmesh/postprocess/polymesh.hpp"

namespace cvtmesh {

struct Histogram {
  std::string name;
  double mean = 0, min = 0, max = 0;
  std::vector<double> edges;  ///< bins + 1, from min to max
  std::vector<int> counts;    ///< bins
};

struct OvtQuality {
  std::vector<Histogram> histograms;  ///< hessian_variation, metric_shape_ratio, modified_volume
  std::vector<CellArray> cell_data;   ///< the same per cell
  double hessian_variation_within = 0;  ///< fraction of cells with hessian_variation <= gamma
  double shape_within = 0;              ///< fraction of cells with metric_shape_ratio <= beta_0
  double volume_spread = 0;             ///< max / min of modified_volume (condition 4: <= beta_1)
  static constexpr double gamma = 0.05, beta0 = 1.6, beta1 = 2;
};

/// cell_volume: #cells; rho: the modulation of eq. (22) (empty: 1).
OvtQuality assess_ovt_quality(const PolyMesh& mesh, const std::vector<Vec3>& seeds,
                              const std::vector<double>& cell_volume, const ConvexFunction& f, const Domain& domain,
                              const std::function<double(const Vec3&)>& rho, int bins = 20);

}  // namespace cvtmesh
