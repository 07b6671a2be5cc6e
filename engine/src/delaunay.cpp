#include "cvtmesh/engine/delaunay.hpp"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <algorithm>
#include <numeric>
#include <tuple>

#include "cvtmesh/engine/parallel.hpp"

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

// Adjacent vertices per vertex, in seed order, as CSR arrays. In 3D every
// finite edge lies in a finite cell: each cell lists its vertices to one
// another (two passes, count then fill), and each seed's list is then deduplicated
// and sorted in parallel. This only reads the triangulation (CGAL's
// adjacent_vertices marks the cells it visits, so cannot run in parallel)
// and costs a fraction of walking around every vertex.
Neighbours neighbours_of(const Delaunay& dt, int n) {
  Neighbours nb;
  nb.offset.assign(n + 1, 0);
  if (dt.dimension() < 1) return nb;
  if (dt.dimension() < 3) {
    std::vector<Delaunay::Vertex_handle> vertex(n), adjacent;
    for (auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v) vertex[v->info()] = v;
    for (int i = 0; i < n; ++i) {
      if (vertex[i] != Delaunay::Vertex_handle()) {
        adjacent.clear();
        dt.finite_adjacent_vertices(vertex[i], std::back_inserter(adjacent));
        for (const auto& w : adjacent) nb.index.push_back(w->info());
        std::sort(nb.index.begin() + nb.offset[i], nb.index.end());
      }
      nb.offset[i + 1] = static_cast<int>(nb.index.size());
    }
    return nb;
  }
  std::vector<std::size_t> start(n + 1, 0);  // with repeats: 3 per incident cell
  for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c)
    for (int k = 0; k < 4; ++k) start[c->vertex(k)->info() + 1] += 3;
  for (int i = 0; i < n; ++i) start[i + 1] += start[i];
  std::vector<int> all(start[n]);
  {
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c) {
      const int v[4] = {c->vertex(0)->info(), c->vertex(1)->info(), c->vertex(2)->info(), c->vertex(3)->info()};
      for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b)
          if (a != b) all[fill[v[a]]++] = v[b];
    }
  }
  // Each seed's list holds every neighbour about five times (once per
  // incident cell and side): marking the ones already kept leaves only the
  // distinct ones to sort. Marks are per thread, and cleared after each seed.
  parallel_for(n, [&](std::size_t i) {
    thread_local std::vector<char> kept_already;
    if (kept_already.size() < static_cast<std::size_t>(n)) kept_already.resize(n, 0);
    int* first = all.data() + start[i];
    int* kept = first;
    for (const int* k = first; k != all.data() + start[i + 1]; ++k)
      if (!kept_already[*k]) kept_already[*k] = 1, *kept++ = *k;
    for (const int* k = first; k != kept; ++k) kept_already[*k] = 0;
    std::sort(first, kept);
    nb.offset[i + 1] = static_cast<int>(kept - first);
  }, 256);
  for (int i = 0; i < n; ++i) nb.offset[i + 1] += nb.offset[i];
  nb.index.resize(nb.offset[n]);
  parallel_for(n, [&](std::size_t i) {
    std::copy(all.data() + start[i], all.data() + start[i] + nb.count(static_cast<int>(i)), nb.index.data() + nb.offset[i]);
  }, 256);
  return nb;
}
}  // namespace

Neighbours delaunay_neighbours(const std::vector<Vec3>& seeds) {
  return neighbours_of(triangulate(seeds), static_cast<int>(seeds.size()));
}

Triangulation delaunay_triangulation(const std::vector<Vec3>& seeds) {
  const Delaunay dt = triangulate(seeds);
  Triangulation t;
  t.neighbours = neighbours_of(dt, static_cast<int>(seeds.size()));
  if (dt.dimension() < 3) return t;
  for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c)
    t.tetrahedra.push_back({c->vertex(0)->info(), c->vertex(1)->info(), c->vertex(2)->info(), c->vertex(3)->info()});
  return t;
}

}  // namespace cvtmesh
