// Where a diagram is restricted: the tetrahedral VOI, or a box (kd-tree leaf,
// merge node, the bounding box of the hierarchical method).
#pragma once
#include "cvtmesh/engine/domain.hpp"

namespace cvtmesh {

struct Region {
  const Domain* domain = nullptr;  ///< the VOI, or null for a box region
  Box box;                         ///< the box region, or the VOI's bounding box (no seed leaves it)

  static Region voi(const Domain& d) { return Region{&d, d.bounding_box()}; }
  static Region of_box(const Box& b) { return Region{nullptr, b}; }
  bool is_box() const { return domain == nullptr; }
  double volume() const { return domain ? domain->volume() : box.volume(); }
  double diagonal() const { return domain ? domain->diagonal() : box.diagonal(); }
};

}  // namespace cvtmesh
