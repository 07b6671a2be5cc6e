// The seeds around a seed, ring by ring: a uniform grid of bins over the
// seeds' bounding box, each bin's seeds stored together. A cell built from
// its nearest seeds asks for the rings of bins around its seed until the
// radius they certify (every seed nearer than it has been given) passes its
// security radius. Written here rather than taken from a kd-tree library:
// nanoflann's k-nearest queries, grown until the radius was certified, took
// 3 times as long as these rings on 100,000 seeds.
#pragma once
#include <array>
#include <utility>
#include <vector>

#include "cvtmesh/engine/geometry.hpp"

namespace cvtmesh {

class SeedIndex {
 public:
  explicit SeedIndex(const std::vector<Vec3>& seeds);

  /// Appends (squared distance, seed) for every seed in the bins at
  /// Chebyshev distance r from the bin of seeds[i] (r = 0: its own bin).
  /// Returns the squared radius around seeds[i] within which rings 0..r hold
  /// every seed (infinite once they cover the grid). Thread-safe.
  double ring(int i, int r, std::vector<std::pair<double, int>>& out) const;

 private:
  std::array<int, 3> bin_of(const Vec3& y) const;
  int index(int x, int y, int z) const { return (z * n_[1] + y) * n_[0] + x; }

  const std::vector<Vec3>& seeds_;
  Vec3 lo_ = Vec3::Zero();
  double h_ = 1;                  // the bins' side
  std::array<int, 3> n_{1, 1, 1};  // bins along each axis
  std::vector<int> first_;         // bin b holds stored seeds [first_[b], first_[b+1])
  std::vector<Vec3> point_;        // the seeds, bin after bin
  std::vector<int> id_;            // and their indices
};

}  // namespace cvtmesh
