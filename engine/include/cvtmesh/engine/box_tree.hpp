// A static bounding-volume hierarchy over boxes: "which tetrahedra (or
// boundary triangles) may meet this box / contain this point".
// Written here rather than taken from CGAL's AABB_tree because the queries are
// box-against-box and point-in-box with arbitrary items (tetrahedra have no
// AABB primitive in CGAL 5.5), and a 50-line median-split tree serves both.
#pragma once
#include <vector>

#include "cvtmesh/engine/geometry.hpp"

namespace cvtmesh {

class BoxTree {
 public:
  BoxTree() = default;
  explicit BoxTree(std::vector<Box> boxes);

  /// Calls visit(i) for each item whose box overlaps q.
  template <class Visit>
  void query(const Box& q, Visit&& visit) const {
    if (node_.empty()) return;
    int stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& nd = node_[stack[--top]];
      if (!nd.box.overlaps(q)) continue;
      if (nd.count > 0) {
        for (int k = nd.first; k < nd.first + nd.count; ++k)
          if (box_[item_[k]].overlaps(q)) visit(item_[k]);
      } else {
        stack[top++] = nd.first;
        stack[top++] = nd.first + 1;
      }
    }
  }
  template <class Visit>
  void query(const Vec3& p, Visit&& visit) const {
    Box q;
    q.lo = q.hi = p;
    query(q, visit);
  }
  int size() const { return static_cast<int>(box_.size()); }

 private:
  struct Node {
    Box box;
    int first = 0;  // first item (leaf) or first child (inner)
    int count = 0;  // items in a leaf, 0 for an inner node
  };
  void build(int node, int begin, int end, std::vector<Vec3>& centre);
  std::vector<Box> box_;
  std::vector<int> item_;
  std::vector<Node> node_;
};

}  // namespace cvtmesh
