// The timings shared by the exact method's benchmarks: medians of whole
// evaluations (as the solver makes them) and of their Delaunay and clipping
// stages, and one default run of the pipeline.
#pragma once
#include <nlohmann/json.hpp>
#include <vector>

#include <string>

#include "cvtmesh/engine/domain.hpp"
#include "cvtmesh/engine/field.hpp"
#include "cvtmesh/engine/region.hpp"

namespace cvtmesh::bench {

/// {eval_seconds, evals_per_second, stages: {delaunay, clipping, integration (the rest)}}.
nlohmann::json evaluation_times(const Region& region, const Field& field, int p, const std::vector<Vec3>& seeds,
                                int repeats);

/// mesh() at its defaults but for seeds, p and threads: {NAME_seconds,
/// NAME_iterations, NAME_evaluations, NAME_status, energy, valid}.
nlohmann::json default_run(const Domain& domain, const Field& field, int seeds, int p, int threads,
                           const std::string& name);

}  // namespace cvtmesh::bench
