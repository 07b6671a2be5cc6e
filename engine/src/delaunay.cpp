#include "cvtmesh/engine/delaunay.hpp"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <algorithm>
#include <numeric>
#include <tuple>

#include "cvtmesh/engine/parallel.hpp"
#include "triangulation_adjacency.hpp"

namespace cvtmesh {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_3<int, K>;
using Cb = CGAL::Delaunay_triangulation_cell_base_3<K>;
#ifndef CVTMESH_STD_THREADS
// The concurrent data structure: CGAL inserts in parallel when given a lock grid.
using Tds = CGAL::Triangulation_data_structure_3<Vb, Cb, CGAL::Parallel_tag>;
#else
// The ThreadSanitizer build has no TBB scheduler (parallel.cpp), and TBB's
// allocator, which the concurrent structure uses, is not instrumented.
using Tds = CGAL::Triangulation_data_structure_3<Vb, Cb>;
#endif
using Delaunay = CGAL::Delaunay_triangulation_3<K, Tds>;

// Below this many seeds the locking costs more than a second thread gains.
constexpr std::size_t parallel_insertion_seeds = 20000;
}  // namespace

std::uint64_t Neighbours::hash() const {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a over the CSR arrays
  auto mix = [&](std::uint64_t v) {
    h ^= v;
    h *= 1099511628211ull;
  };
  for (int v : offset) mix(static_cast<std::uint64_t>(v));
  for (int v : index) mix(static_cast<std::uint64_t>(v));
  return h;
}

namespace {
// CGAL's predicates break cospherical ties by a symbolic perturbation, so the
// triangulation of distinct points is the same whatever the insertion order,
// and parallel insertion gives the same adjacency as the sequential one.
// Duplicates are the exception (which copy keeps the vertex depends on the
// order): when there are any, the triangulation is rebuilt from the first
// copy of each point, which then owns the cell.
Delaunay triangulate(const std::vector<Vec3>& seeds) {
  auto build = [&](const std::vector<int>& ids) {
    std::vector<std::pair<K::Point_3, int>> pts;
    pts.reserve(ids.size());
    Box box = Box::empty();
    for (int i : ids) {
      pts.emplace_back(K::Point_3(seeds[i].x(), seeds[i].y(), seeds[i].z()), i);
      box.extend(seeds[i]);
    }
#ifndef CVTMESH_STD_THREADS
    if (ids.size() >= parallel_insertion_seeds && ThreadLimit::active() >= 2) {
      Delaunay::Lock_data_structure locks(
          CGAL::Bbox_3(box.lo.x(), box.lo.y(), box.lo.z(), box.hi.x(), box.hi.y(), box.hi.z()), 50);
      Delaunay dt(pts.begin(), pts.end(), &locks);
      dt.set_lock_data_structure(nullptr);
      return dt;
    }
#endif
    return Delaunay(pts.begin(), pts.end());
  };
  std::vector<int> ids(seeds.size());
  std::iota(ids.begin(), ids.end(), 0);
  Delaunay dt = build(ids);
  if (dt.number_of_vertices() == seeds.size()) return dt;
  auto lex = [&](int a, int b) {
    const Vec3 &p = seeds[a], &q = seeds[b];
    return std::tie(p.x(), p.y(), p.z(), a) < std::tie(q.x(), q.y(), q.z(), b);
  };
  std::sort(ids.begin(), ids.end(), lex);
  ids.erase(std::unique(ids.begin(), ids.end(), [&](int a, int b) { return seeds[a] == seeds[b]; }), ids.end());
  return build(ids);
}

}  // namespace

Neighbours delaunay_neighbours(const std::vector<Vec3>& seeds) {
  return detail::neighbours_of(triangulate(seeds), static_cast<int>(seeds.size()));
}

Triangulation delaunay_triangulation(const std::vector<Vec3>& seeds) {
  const Delaunay dt = triangulate(seeds);
  return {detail::neighbours_of(dt, static_cast<int>(seeds.size())), detail::tetrahedra_of(dt)};
}

}  // namespace cvtmesh
