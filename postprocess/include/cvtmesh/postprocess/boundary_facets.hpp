// The VOI's boundary triangles grouped into planar facets: edge-adjacent
// coplanar triangles of one surface label. A cell's pieces on one facet are
// one face of the mesh.
#pragma once
#include <utility>
#include <vector>

#include "cvtmesh/engine/domain.hpp"

namespace cvtmesh {

class BoundaryFacets {
 public:
  explicit BoundaryFacets(const Domain& domain);

  /// The facet of a VOI face, -1 for inner faces.
  int facet_of_face(int f) const { return face_facet_[f]; }
  int count() const { return static_cast<int>(label_.size()); }
  int label(int k) const { return label_[k]; }
  /// Outward unit normal of facet k.
  const Vec3& normal(int k) const { return normal_[k]; }
  /// An edge between two facets: points on it are corners of faces.
  bool is_crease(int a, int b) const;
  bool is_crease_point(int v) const { return crease_point_[v]; }

 private:
  std::vector<int> face_facet_;
  std::vector<int> label_;
  std::vector<Vec3> normal_;
  std::vector<std::pair<int, int>> crease_edge_;  // (lower, higher), sorted
  std::vector<char> crease_point_;
};

}  // namespace cvtmesh
