// Which kd-tree nodes of the hierarchical method matter for the mesh: the
// box outside the VOI holds seeds whose cells the clip drops (IV-D3 (b)), and
// those far enough from the VOI need no optimisation.
#pragma once
#include "cvtmesh/engine/domain.hpp"
#include "cvtmesh/engine/field.hpp"
#include "cvtmesh/kdtree/kdtree.hpp"

namespace cvtmesh {

/// Whether the cells of a node's seeds in `part` of its box (the box itself,
/// or a merge's cut face) may reach the VOI: whether part, grown by three of
/// the node's longest cell extents, meets the bounding box of a VOI
/// tetrahedron. `shapes`: the Lp field whose metric M shapes the cells, at
/// power p.
bool reaches_voi(const Domain& voi, const Field& shapes, int p, const KdNode& node, const Box& part);

}  // namespace cvtmesh
