// The faces through each vertex of a convex piece: their planes define the
// vertex, and so how it moves with the seeds (energy.hpp).
#pragma once
#include <vector>

#include "cvtmesh/engine/convex_cell.hpp"

namespace cvtmesh {

class VertexFaces {
 public:
  /// Faces kept per vertex; more meet only at degenerate vertices.
  static constexpr int kMaxFaces = 8;

  void build(const ConvexCell& piece);
  /// The faces through vertex v (at most kMaxFaces).
  const int* of(int v) const { return faces_.data() + static_cast<std::size_t>(v) * kMaxFaces; }
  int count(int v) const { return count_[v]; }

 private:
  std::vector<int> count_;
  std::vector<int> faces_;
};

}  // namespace cvtmesh
