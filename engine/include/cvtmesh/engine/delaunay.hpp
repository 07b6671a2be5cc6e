// Voronoi neighbours of seeds, from CGAL's Delaunay triangulation (exact
// predicates decide the topology). The only translation unit that includes
// CGAL's triangulation headers is delaunay.cpp.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "cvtmesh/engine/geometry.hpp"

namespace cvtmesh {

/// Compressed adjacency: the neighbours of seed i are index[offset[i], offset[i+1]),
/// in increasing order. A seed that duplicates an earlier one has none.
struct Neighbours {
  std::vector<int> offset;
  std::vector<int> index;
  int count(int i) const { return offset[i + 1] - offset[i]; }
  const int* begin(int i) const { return index.data() + offset[i]; }
  const int* end(int i) const { return index.data() + offset[i + 1]; }
  /// A hash of the whole adjacency: equal hashes mean (almost surely) equal topology.
  std::uint64_t hash() const;
};

/// seeds: N points. Returns the Delaunay neighbours of each seed.
Neighbours delaunay_neighbours(const std::vector<Vec3>& seeds);

/// The neighbours and the finite tetrahedra (seed indices) of one triangulation.
struct Triangulation {
  Neighbours neighbours;
  std::vector<std::array<int, 4>> tetrahedra;
};
Triangulation delaunay_triangulation(const std::vector<Vec3>& seeds);

}  // namespace cvtmesh
