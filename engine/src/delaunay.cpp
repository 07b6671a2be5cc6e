#include "cvtmesh/engine/delaunay.hpp"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <algorithm>

namespace cvtmesh {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_3<int, K>;
using Cb = CGAL::Delaunay_triangulation_cell_base_3<K>;
using Tds = CGAL::Triangulation_data_structure_3<Vb, Cb>;
using Delaunay = CGAL::Delaunay_triangulation_3<K, Tds>;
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
Delaunay triangulate(const std::vector<Vec3>& seeds) {
  std::vector<std::pair<K::Point_3, int>> pts;
  pts.reserve(seeds.size());
  for (std::size_t i = 0; i < seeds.size(); ++i)
    pts.emplace_back(K::Point_3(seeds[i].x(), seeds[i].y(), seeds[i].z()), static_cast<int>(i));
  return Delaunay(pts.begin(), pts.end());
}

// Adjacent vertices per vertex, in seed order: one pass that fills the CSR
// arrays directly (CGAL's finite-edge iterator, which circulates around each
// edge to skip repeats, is three times slower).
Neighbours neighbours_of(const Delaunay& dt, int n) {
  Neighbours nb;
  nb.offset.assign(n + 1, 0);
  if (dt.dimension() < 1) return nb;
  std::vector<Delaunay::Vertex_handle> vertex(n);
  for (auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v) vertex[v->info()] = v;
  nb.index.reserve(16 * static_cast<std::size_t>(n));
  std::vector<Delaunay::Vertex_handle> adjacent;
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
