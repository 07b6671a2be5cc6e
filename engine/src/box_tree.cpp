#include "cvtmesh/engine/box_tree.hpp"

#include <algorithm>
#include <numeric>

namespace cvtmesh {

BoxTree::BoxTree(std::vector<Box> boxes) : box_(std::move(boxes)) {
  if (box_.empty()) return;
  item_.resize(box_.size());
  std::iota(item_.begin(), item_.end(), 0);
  std::vector<Vec3> centre(box_.size());
  for (std::size_t i = 0; i < box_.size(); ++i) centre[i] = box_[i].center();
  node_.reserve(2 * box_.size() / 2 + 1);
  node_.emplace_back();
  build(0, 0, static_cast<int>(item_.size()), centre);
}

// Median split on the widest axis of the item centres; leaves of <= 4 items.
// Depth stays below 64 because each split halves the range.
void BoxTree::build(int node, int begin, int end, std::vector<Vec3>& centre) {
  Box b = Box::empty(), c = Box::empty();
  for (int k = begin; k < end; ++k) {
    b.extend(box_[item_[k]].lo);
    b.extend(box_[item_[k]].hi);
    c.extend(centre[item_[k]]);
  }
  node_[node].box = b;
  if (end - begin <= 4) {
    node_[node].first = begin;
    node_[node].count = end - begin;
    return;
  }
  int axis = 0;
  (c.hi - c.lo).maxCoeff(&axis);
  const int mid = (begin + end) / 2;
  std::nth_element(item_.begin() + begin, item_.begin() + mid, item_.begin() + end,
                   [&](int i, int j) { return centre[i][axis] < centre[j][axis]; });
  const int child = static_cast<int>(node_.size());
  node_.emplace_back();
  node_.emplace_back();
  node_[node].first = child;
  node_[node].count = 0;
  build(child, begin, mid, centre);
  build(child + 1, mid, end, centre);
}

}  // namespace cvtmesh
