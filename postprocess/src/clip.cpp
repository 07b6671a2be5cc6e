#include "cvtmesh/postprocess/clip.hpp"

#include "cvtmesh/engine/parallel.hpp"
#include "cvtmesh/engine/rvd.hpp"

namespace cvtmesh {

std::vector<Vec3> drop_low_volume_seeds(const Domain& voi, const std::vector<Vec3>& seeds, double threshold,
                                        int& removed) {
  const RestrictedDiagram rvd(Region::voi(voi), seeds);
  std::vector<double> volume(seeds.size(), 0.0);
  parallel_for(seeds.size(), [&](std::size_t i) {
    thread_local std::vector<ConvexCell> pieces;
    rvd.cell(static_cast<int>(i), pieces);
    for (const auto& p : pieces) volume[i] += p.volume();
  });
  const double floor = threshold * voi.volume() / static_cast<double>(seeds.size());
  std::vector<Vec3> kept;
  for (std::size_t i = 0; i < seeds.size(); ++i)
    if (volume[i] > 0 && volume[i] >= floor) kept.push_back(seeds[i]);
  removed = static_cast<int>(seeds.size() - kept.size());
  return kept;
}

}  // namespace cvtmesh
