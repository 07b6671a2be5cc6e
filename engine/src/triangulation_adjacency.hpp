// The adjacency of a CGAL triangulation (Delaunay or regular) whose vertices
// carry their point's index as info: one template for delaunay.cpp and
// regular.cpp, the only translation units that include CGAL's triangulations.
#pragma once
#include <algorithm>
#include <array>
#include <iterator>
#include <vector>

#include "cvtmesh/engine/delaunay.hpp"
#include "cvtmesh/engine/parallel.hpp"

namespace cvtmesh::detail {

// Adjacent vertices per vertex, in seed order, as CSR arrays. In 3D every
// finite edge lies in a finite cell: each cell lists its vertices to one
// another (two passes, count then fill), and each seed's list is then deduplicated
// and sorted in parallel. This only reads the triangulation (CGAL's
// adjacent_vertices marks the cells it visits, so cannot run in parallel)
// and costs a fraction of walking around every vertex.
template <class Tr>
Neighbours neighbours_of(const Tr& dt, int n) {
  Neighbours nb;
  nb.offset.assign(n + 1, 0);
  if (dt.dimension() < 1) return nb;
  if (dt.dimension() < 3) {
    std::vector<typename Tr::Vertex_handle> vertex(n), adjacent;
    for (auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v) vertex[v->info()] = v;
    for (int i = 0; i < n; ++i) {
      if (vertex[i] != typename Tr::Vertex_handle()) {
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

/// The finite tetrahedra of dt, as point indices, in an order that does not
/// depend on the order of insertion (parallel insertion leaves cells and their
/// corners in an order that varies from run to run): each tetrahedron's
/// corners ascending, the last two swapped where that sort is an odd
/// permutation (so that the orientation is kept), and the tetrahedra sorted.
/// Whatever is computed from the corners then rounds alike in every run.
template <class Tr>
std::vector<std::array<int, 4>> tetrahedra_of(const Tr& dt) {
  std::vector<std::array<int, 4>> tets;
  if (dt.dimension() < 3) return tets;
  tets.reserve(dt.number_of_finite_cells());
  for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c)
    tets.push_back({c->vertex(0)->info(), c->vertex(1)->info(), c->vertex(2)->info(), c->vertex(3)->info()});
  parallel_for(tets.size(), [&](std::size_t t) {
    std::array<int, 4>& v = tets[t];
    bool odd = false;  // insertion sort, counting the swaps
    for (int a = 1; a < 4; ++a)
      for (int b = a; b > 0 && v[b - 1] > v[b]; --b) std::swap(v[b - 1], v[b]), odd = !odd;
    if (odd) std::swap(v[2], v[3]);
  }, 4096);
  std::sort(tets.begin(), tets.end());
  return tets;
}

}  // namespace cvtmesh::detail
