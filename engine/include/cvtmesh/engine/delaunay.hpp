// Voronoi neighbours of seeds, from CGAL's Delaunay triangulation, and power
// neighbours of weighted sites, from its regular triangulation (exact
// predicates decide the topology). The only translation units that include
// CGAL's triangulation headers are delaunay.cpp and regular.cpp.
#pragma once
#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "cvtmesh/engine/geometry.hpp"

namespace cvtmesh {

/// One seed's neighbours, in increasing order.
struct NeighbourList {
  const int* first = nullptr;
  const int* last = nullptr;
  int count() const { return static_cast<int>(last - first); }
  const int* begin() const { return first; }
  const int* end() const { return last; }
  /// The place of seed k in the list, or -1.
  int slot(int k) const {
    const int* s = std::lower_bound(first, last, k);
    return s != last && *s == k ? static_cast<int>(s - first) : -1;
  }
};

/// Compressed adjacency: the neighbours of seed i are index[offset[i], offset[i+1]),
/// in increasing order. A seed that duplicates an earlier one has none.
struct Neighbours {
  std::vector<int> offset;
  std::vector<int> index;
  int count(int i) const { return offset[i + 1] - offset[i]; }
  const int* begin(int i) const { return index.data() + offset[i]; }
  const int* end(int i) const { return index.data() + offset[i + 1]; }
  NeighbourList of(int i) const { return {begin(i), end(i)}; }
  /// A hash of the whole adjacency: equal hashes mean (almost surely) equal topology.
  std::uint64_t hash() const;
};

/// seeds: N points. Returns the Delaunay neighbours of each seed.
Neighbours delaunay_neighbours(const std::vector<Vec3>& seeds);

/// The vertices of the Voronoi diagram, from which a seed's cell is read off
/// the triangulation instead of being cut from the VOI by every neighbour's
/// bisector: vertex t is the circumcentre of finite tetrahedron t, and the
/// star of seed i lists the tetrahedra incident to it. A seed whose cell is
/// not read off its star is marked `clip`: seeds on the convex hull of the
/// seeds (their cells are unbounded), duplicates, and the seeds of
/// tetrahedra whose circumcentre is within rounding of an adjacent one's
/// (cospherical seeds, as on a lattice), where clipping merges the two
/// vertices into one.
struct VoronoiVertices {
  std::vector<std::array<int, 4>> tetrahedron;  // positively oriented, seed indices
  std::vector<Vec3> vertex;
  std::vector<int> offset, star;
  std::vector<char> clip;
  std::vector<int> order;  // every seed once: those of the triangulation spatially sorted, then duplicates
  bool empty() const { return vertex.empty(); }
  bool readable(int i) const { return !empty() && !clip[i]; }
  const int* star_begin(int i) const { return star.data() + offset[i]; }
  const int* star_end(int i) const { return star.data() + offset[i + 1]; }
};

/// The Delaunay neighbours and the Voronoi vertices of one triangulation.
struct VoronoiDiagram {
  Neighbours neighbours;
  VoronoiVertices vertices;
};
VoronoiDiagram voronoi_diagram(const std::vector<Vec3>& seeds);

/// The neighbours and the finite tetrahedra (seed indices) of one triangulation.
struct Triangulation {
  Neighbours neighbours;
  std::vector<std::array<int, 4>> tetrahedra;
};
Triangulation delaunay_triangulation(const std::vector<Vec3>& seeds);

/// Weighted points (p_i, w_i) of a power diagram, whose cell i is
///   { y : |y - p_i|^2 - w_i <= |y - p_j|^2 - w_j for every j }.
/// With p_i = x_i and w_i = 0 it is the Voronoi diagram of the x_i.
struct PowerSites {
  std::vector<Vec3> point;
  std::vector<double> weight;
};

/// The half-space of cell i against site k: half the power difference,
/// (|y - p_i|^2 - w_i - |y - p_k|^2 + w_k) / 2 <= 0, which is bisector(p_i, p_k)
/// for equal weights. Planes i|k and k|i are exact negatives of each other.
inline Plane power_bisector(const PowerSites& s, int i, int k) {
  const Vec3 &pi = s.point[i], &pk = s.point[k];
  const Vec3 n = pk - pi;
  return Plane{n, 0.5 * (n.dot(pk + pi) - (s.weight[k] - s.weight[i]))};
}

/// The power neighbours of each site (the regular triangulation's edges); a
/// hidden site (its cell is empty) or a duplicate of an earlier one has none.
Neighbours regular_neighbours(const PowerSites& sites);
/// The neighbours and the finite tetrahedra of the regular triangulation.
Triangulation regular_triangulation(const PowerSites& sites);

}  // namespace cvtmesh
