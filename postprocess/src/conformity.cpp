#include "cvtmesh/postprocess/conformity.hpp"

#include <algorithm>

#include "cvtmesh/engine/parallel.hpp"
#include "cvtmesh/engine/rvd.hpp"

namespace cvtmesh {

std::vector<Vec3> drop_low_volume_seeds(const Domain& voi, const Box& box, const std::vector<Vec3>& seeds,
                                        double threshold, int& removed, std::size_t at_most,
                                        const std::optional<PowerSites>& power) {
  const RestrictedDiagram clipped(Region::voi(voi), seeds, power), whole(Region::of_box(box), seeds, power);
  std::vector<double> fraction(seeds.size(), 0);  // of the cell's volume kept in the VOI; -1: dropped
  parallel_for(seeds.size(), [&](std::size_t i) {
    thread_local std::vector<ConvexCell> pieces;
    double in_voi = 0, in_box = 0;
    clipped.cell(static_cast<int>(i), pieces);
    for (const auto& p : pieces) in_voi += p.volume();
    whole.cell(static_cast<int>(i), pieces);
    for (const auto& p : pieces) in_box += p.volume();
    fraction[i] = in_voi > 0 && in_voi >= threshold * in_box ? in_voi / in_box : -1;
  });
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < seeds.size(); ++i)
    if (fraction[i] >= 0) order.push_back(i);
  if (order.size() > at_most) {
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return fraction[a] > fraction[b]; });
    order.resize(at_most);
    std::sort(order.begin(), order.end());
  }
  std::vector<Vec3> kept;
  for (std::size_t i : order) kept.push_back(seeds[i]);
  removed = static_cast<int>(seeds.size() - kept.size());
  return kept;
}

}  // namespace cvtmesh
