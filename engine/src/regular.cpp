#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_3.h>
#include <CGAL/Regular_triangulation_cell_base_3.h>
#include <CGAL/Regular_triangulation_vertex_base_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <tuple>

#include "cvtmesh/engine/delaunay.hpp"
#include "cvtmesh/engine/parallel.hpp"
#include "triangulation_adjacency.hpp"

namespace cvtmesh {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_3<int, K, CGAL::Regular_triangulation_vertex_base_3<K>>;
using Cb = CGAL::Regular_triangulation_cell_base_3<K>;
#ifndef CVTMESH_STD_THREADS
using Tds = CGAL::Triangulation_data_structure_3<Vb, Cb, CGAL::Parallel_tag>;  // as delaunay.cpp
#else
using Tds = CGAL::Triangulation_data_structure_3<Vb, Cb>;
#endif
using Regular = CGAL::Regular_triangulation_3<K, Tds>;
constexpr std::size_t parallel_insertion_sites = 20000;

// The regular triangulation of the distinct weighted points, each kept as its
// first copy (symbolic perturbation makes the result independent of the
// insertion order, as in delaunay.cpp). Hidden points get no vertex.
Regular triangulate(const PowerSites& s) {
  if (s.point.size() != s.weight.size()) throw std::logic_error("power sites: one weight per point");
  std::vector<int> ids(s.point.size());
  std::iota(ids.begin(), ids.end(), 0);
  auto key = [&](int a) { return std::tie(s.point[a].x(), s.point[a].y(), s.point[a].z(), s.weight[a]); };
  std::sort(ids.begin(), ids.end(), [&](int a, int b) { return std::tuple_cat(key(a), std::tie(a)) < std::tuple_cat(key(b), std::tie(b)); });
  ids.erase(std::unique(ids.begin(), ids.end(), [&](int a, int b) { return key(a) == key(b); }), ids.end());
  std::vector<std::pair<K::Weighted_point_3, int>> pts;
  pts.reserve(ids.size());
  Box box = Box::empty();
  for (int i : ids) {
    const Vec3& p = s.point[i];
    pts.emplace_back(K::Weighted_point_3(K::Point_3(p.x(), p.y(), p.z()), s.weight[i]), i);
    box.extend(p);
  }
#ifndef CVTMESH_STD_THREADS
  if (ids.size() >= parallel_insertion_sites && ThreadLimit::active() >= 2) {
    Regular::Lock_data_structure locks(
        CGAL::Bbox_3(box.lo.x(), box.lo.y(), box.lo.z(), box.hi.x(), box.hi.y(), box.hi.z()), 50);
    Regular rt(pts.begin(), pts.end(), &locks);
    rt.set_lock_data_structure(nullptr);
    return rt;
  }
#endif
  return Regular(pts.begin(), pts.end());
}
}  // namespace

Neighbours regular_neighbours(const PowerSites& sites) {
  return detail::neighbours_of(triangulate(sites), static_cast<int>(sites.point.size()));
}

Triangulation regular_triangulation(const PowerSites& sites) {
  const Regular rt = triangulate(sites);
  return {detail::neighbours_of(rt, static_cast<int>(sites.point.size())), detail::tetrahedra_of(rt)};
}

}  // namespace cvtmesh
