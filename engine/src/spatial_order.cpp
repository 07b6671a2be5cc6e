#include "cvtmesh/engine/spatial_order.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/hilbert_sort.h>
#include <CGAL/property_map.h>

#include <cstddef>
#include <numeric>

namespace cvtmesh {

std::vector<int> hilbert_order(const std::vector<Vec3>& points) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::vector<K::Point_3> point;
  point.reserve(points.size());
  for (const Vec3& p : points) point.emplace_back(p.x(), p.y(), p.z());
  std::vector<std::size_t> order(points.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  using Traits = CGAL::Spatial_sort_traits_adapter_3<K, CGAL::Pointer_property_map<K::Point_3>::type>;
  CGAL::hilbert_sort(order.begin(), order.end(), Traits(CGAL::make_property_map(point)),
                     CGAL::Hilbert_sort_median_policy());
  return std::vector<int>(order.begin(), order.end());
}

}  // namespace cvtmesh
