// The timing shared by the evaluation benchmarks: medians of whole
// evaluations (as the solver makes them) and of their Delaunay and clipping stages.
#pragma once
#include <nlohmann/json.hpp>
#include <vector>

#include "cvtmesh/engine/field.hpp"
#include "cvtmesh/engine/region.hpp"

namespace cvtmesh::bench {

/// {eval_seconds, evals_per_second, stages: {delaunay, clipping, integration (the rest)}}.
nlohmann::json evaluation_times(const Region& region, const Field& field, int p, const std::vector<Vec3>& seeds,
                                int repeats);

}  // namespace cvtmesh::bench
