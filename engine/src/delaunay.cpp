#include "cvtmesh/engine/delaunay.hpp"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_cell_base_with_info_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <tuple>

#include "cvtmesh/engine/parallel.hpp"
#include "cvtmesh/engine/tolerances.hpp"
#include "triangulation_adjacency.hpp"

namespace cvtmesh {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_3<int, K>;
// Cells carry their index among the finite tetrahedra (voronoi_vertices_of).
using Cb = CGAL::Triangulation_cell_base_with_info_3<int, K, CGAL::Delaunay_triangulation_cell_base_3<K>>;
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

// The circumcentres of the finite tetrahedra and each seed's star (CSR, as
// neighbours_of), with the seeds whose cells must be clipped marked and those
// on the hull in `on_hull`. `reach`: the seeds' largest coordinate and extent,
// the scale of the rounding of clipped vertices.
VoronoiVertices voronoi_vertices_of(Delaunay& dt, int n, double reach, std::vector<char>& on_hull) {
  VoronoiVertices vv;
  if (dt.dimension() < 3) return vv;
  std::vector<Delaunay::Cell_handle> cells;
  cells.reserve(dt.number_of_finite_cells());
  for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c) {
    c->info() = static_cast<int>(cells.size());
    cells.push_back(c);
  }
  const std::size_t nt = cells.size();
  vv.tetrahedron.resize(nt);
  vv.vertex.resize(nt);
  parallel_for(nt, [&](std::size_t t) {
    const auto& c = cells[t];
    int by_seed[4] = {0, 1, 2, 3};
    for (int k = 0; k < 4; ++k) vv.tetrahedron[t][k] = c->vertex(k)->info();
    // From the corners in seed order: the same rounding whatever order the
    // (parallel) insertion left them in.
    std::sort(by_seed, by_seed + 4, [&](int a, int b) { return vv.tetrahedron[t][a] < vv.tetrahedron[t][b]; });
    const auto& p = c->vertex(by_seed[0])->point();
    const auto cc = CGAL::circumcenter(p, c->vertex(by_seed[1])->point(), c->vertex(by_seed[2])->point(),
                                       c->vertex(by_seed[3])->point());
    vv.vertex[t] = Vec3(cc.x(), cc.y(), cc.z());
  }, 1024);
  // Per tetrahedron: bit k set if its face k is on the hull, bit 4 if its
  // circumcentre is within rounding of an adjacent tetrahedron's (or not finite).
  std::vector<unsigned char> flag(nt, 0);
  const double close2 = std::pow(tol::dual_vertex_rel * reach, 2);
  parallel_for(nt, [&](std::size_t t) {
    const auto& c = cells[t];
    unsigned char f = vv.vertex[t].allFinite() ? 0 : 16;
    for (int k = 0; k < 4; ++k) {
      const auto nb = c->neighbor(k);
      if (dt.is_infinite(nb)) {
        f |= 1u << k;
        continue;
      }
      if ((vv.vertex[nb->info()] - vv.vertex[t]).squaredNorm() <= close2) f |= 16;
    }
    flag[t] = f;
  }, 1024);
  vv.clip.assign(n, 0);
  on_hull.assign(n, 0);
  vv.offset.assign(n + 1, 0);
  for (std::size_t t = 0; t < nt; ++t)
    for (int k = 0; k < 4; ++k) {
      const int i = vv.tetrahedron[t][k];
      ++vv.offset[i + 1];
      // A hull face's three corners are on the hull; any corner of a
      // degenerate tetrahedron touches the merged vertex.
      if (flag[t] & 15 & ~(1u << k)) on_hull[i] = vv.clip[i] = 1;
      if (flag[t] & 16) vv.clip[i] = 1;
    }
  for (int i = 0; i < n; ++i) vv.offset[i + 1] += vv.offset[i];
  vv.star.resize(vv.offset[n]);
  std::vector<int> fill(vv.offset.begin(), vv.offset.end() - 1);
  for (std::size_t t = 0; t < nt; ++t)
    for (int k = 0; k < 4; ++k) vv.star[fill[vv.tetrahedron[t][k]]++] = static_cast<int>(t);
  // CGAL keeps vertices in the order of its spatial sort: cells visited in
  // that order find their stars close together in memory.
  vv.order.reserve(n);
  for (auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v) vv.order.push_back(v->info());
  // Seeds the triangulation left out (duplicates) have no star; they come last.
  for (int i = 0; i < n; ++i)
    if (vv.offset[i + 1] == vv.offset[i]) {
      vv.clip[i] = 1;
      vv.order.push_back(i);
    }
  return vv;
}

// Each seed's neighbours, the other corners of its star, distinct and
// sorted (marks per thread, cleared after each seed). The link of a seed
// inside the hull is a triangulated sphere, F = ns triangles, E = 3F/2 edges,
// so by Euler's formula it has 2 + ns/2 vertices: only hull seeds are counted.
Neighbours neighbours_of_stars(const VoronoiVertices& vv, const std::vector<char>& on_hull, int n) {
  Neighbours nb;
  nb.offset.assign(n + 1, 0);
  auto corners = [&](int i, auto&& keep) {
    thread_local std::vector<char> kept_already;
    thread_local std::vector<int> kept;
    if (kept_already.size() < static_cast<std::size_t>(n)) kept_already.resize(n, 0);
    kept.clear();
    for (const int* t = vv.star_begin(i); t != vv.star_end(i); ++t)
      for (int k : vv.tetrahedron[*t])
        if (k != i && !kept_already[k]) kept_already[k] = 1, kept.push_back(k);
    for (int k : kept) kept_already[k] = 0;
    keep(kept);
  };
  for (int i = 0; i < n; ++i) {
    const int ns = static_cast<int>(vv.star_end(i) - vv.star_begin(i));
    if (ns > 0 && !on_hull[i]) nb.offset[i + 1] = 2 + ns / 2;
  }
  parallel_for(n, [&](std::size_t i) {
    if (on_hull[i]) corners(static_cast<int>(i), [&](const std::vector<int>& kept) { nb.offset[i + 1] = static_cast<int>(kept.size()); });
  }, 256);
  for (int i = 0; i < n; ++i) nb.offset[i + 1] += nb.offset[i];
  nb.index.resize(nb.offset[n]);
  // In the spatial order, neighbouring seeds read the same tetrahedra.
  parallel_for(n, [&](std::size_t k) {
    const int i = vv.order[k];
    corners(i, [&](std::vector<int>& kept) {
      if (static_cast<int>(kept.size()) != nb.count(i)) throw std::logic_error("a Delaunay star is not a ball");
      std::sort(kept.begin(), kept.end());
      std::copy(kept.begin(), kept.end(), nb.index.begin() + nb.offset[i]);
    });
  }, 256);
  return nb;
}

}  // namespace

Neighbours delaunay_neighbours(const std::vector<Vec3>& seeds) {
  return detail::neighbours_of(triangulate(seeds), static_cast<int>(seeds.size()));
}

Triangulation delaunay_triangulation(const std::vector<Vec3>& seeds) {
  const Delaunay dt = triangulate(seeds);
  return {detail::neighbours_of(dt, static_cast<int>(seeds.size())), detail::tetrahedra_of(dt)};
}

VoronoiDiagram voronoi_diagram(const std::vector<Vec3>& seeds) {
  Delaunay dt = triangulate(seeds);
  const int n = static_cast<int>(seeds.size());
  Box box = Box::empty();
  for (const Vec3& x : seeds) box.extend(x);
  const double reach = n ? std::max(box.lo.cwiseAbs().maxCoeff(), box.hi.cwiseAbs().maxCoeff()) + box.diagonal() : 0;
  std::vector<char> on_hull;
  VoronoiVertices vv = voronoi_vertices_of(dt, n, reach, on_hull);
  if (vv.empty()) return {detail::neighbours_of(dt, n), {}};
  Neighbours nb = neighbours_of_stars(vv, on_hull, n);
  return {std::move(nb), std::move(vv)};
}

}  // namespace cvtmesh
