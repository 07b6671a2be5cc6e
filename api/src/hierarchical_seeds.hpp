// The hierarchical method's part of the pipeline (IV-D): the seeds of one
// VOI from the hierarchy over its bounding box, clipped once and polished,
// and the report of its leaves, merges and polish.
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "cvtmesh/cvtmesh.hpp"
#include "cvtmesh/engine/cell_energy.hpp"

namespace cvtmesh {

// The model with the density multiplied by a falloff's factor: the field of
// density_falloff, or the factor itself.
using WithFalloff = std::function<std::unique_ptr<EnergyModel>(const Field& falloff, const Field::Scalar& factor)>;

/// IV-D: the hierarchy over the bounding box, then one clip by the VOI. field:
/// the Lp field whose seed density shares the seeds between boxes (OVT's
/// size_field); model: the energy of the leaves, merges and polish; shapes:
/// the Lp field whose metric shapes the cells, so that the nodes too far from
/// the VOI for their cells to reach it are left out (null: none is, OVT's
/// cells follow its function instead).
std::vector<Vec3> hierarchical_seeds(const Domain& domain, const Field& field, const Field* shapes,
                                     const EnergyModel& model, const WithFalloff& with_falloff, const Options& options,
                                     Report& report);

/// Adds a part's hierarchical report to the run's.
void add_hierarchical(Report& into, const Report& part);

}  // namespace cvtmesh
