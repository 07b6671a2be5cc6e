#include "cvtmesh/merge/voi_reach.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

namespace cvtmesh {

bool reaches_voi(const Domain& voi, const Field& shapes, int p, const KdNode& node, const Box& part) {
  // A cell is a ball of the metric M, longest along M's smallest singular
  // value: the node's mean spacing cbrt(volume / seeds), stretched by how
  // that value compares with their geometric mean (M at the box's centre).
  const Vec3 sv = Eigen::JacobiSVD<Mat3>(shapes.sample(node.box.center(), p).M).singularValues();
  const double spacing = std::cbrt(node.box.volume() / std::max(1, node.seeds));
  const double margin = 3 * spacing * std::cbrt(sv.prod()) / sv.minCoeff();
  const Box grown{part.lo - Vec3::Constant(margin), part.hi + Vec3::Constant(margin)};
  bool meets = false;
  voi.tet_tree().query(grown, [&](int) { meets = true; });
  return meets;
}

}  // namespace cvtmesh
