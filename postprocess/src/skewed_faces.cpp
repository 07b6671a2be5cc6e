#include "skewed_faces.hpp"

#include <algorithm>
#include <cmath>

#include "cvtmesh/postprocess/cell_geometry.hpp"
#include "cvtmesh/postprocess/quality.hpp"

namespace cvtmesh {

namespace {

// Divergence flux int x.n dA / 3 (relative to o) of a loop fanned from the
// mean of its points, as cell_geometry fans faces.
double fan_flux(const std::vector<int>& loop, const std::vector<Vec3>& position, const Vec3& o) {
  Vec3 m = Vec3::Zero();
  for (int v : loop) m += position[v];
  m /= static_cast<double>(loop.size());
  double flux = 0;
  for (std::size_t k = 0; k < loop.size(); ++k)
    flux += (m - o).dot((position[loop[k]] - o).cross(position[loop[(k + 1) % loop.size()]] - o)) / 6.0;
  return flux;
}

// A boundary polygon of one cell, the facets it covers and its skewness.
struct BoundaryGroup {
  int polygon;
  std::vector<int> facets;
  double skewness;
};

}  // namespace

double merge_skewed_boundary_faces(CellPolygons& cell, const std::vector<char>& interior,
                                   const BoundaryFacets& facets, const BoundaryMerge& merge, int& merged) {
  const double cos_bend = std::cos(merge.feature_angle * M_PI / 180);
  const Vec3 centre = cell_centroid(cell);
  const Vec3 o = cell.position[0];
  // Infinite where the face's pyramid from the centre is inverted (a cell
  // wrapped around a concave part of the surface): checkMesh fails that too.
  auto skewness = [&](const std::vector<int>& loop) {
    const int n = static_cast<int>(loop.size());
    const Vec3 fc = loop_centroid(cell.position, loop.data(), n), area = loop_area(cell.position, loop.data(), n);
    if ((fc - centre).dot(area) <= 0) return HUGE_VAL;
    return face_skewness(cell.position, loop.data(), n, fc, area, centre, nullptr);
  };
  std::vector<BoundaryGroup> groups;
  for (std::size_t p = 0; p < cell.polygon.size(); ++p)
    if (cell.polygon[p].tag.kind() == PlaneKind::TetFace)
      groups.push_back({static_cast<int>(p), {static_cast<int>(cell.polygon[p].tag.id())},
                        skewness(cell.polygon[p].vertex)});
  auto directed_edges = [&](int p, std::vector<std::pair<int, int>>& e) {
    const auto& l = cell.polygon[p].vertex;
    for (std::size_t k = 0; k < l.size(); ++k) e.emplace_back(l[k], l[(k + 1) % l.size()]);
  };
  auto compatible = [&](const BoundaryGroup& a, const BoundaryGroup& b) {
    if (facets.label(a.facets[0]) != facets.label(b.facets[0])) return false;
    for (int i : a.facets)
      for (int j : b.facets)
        if (facets.normal(i).dot(facets.normal(j)) >= cos_bend) return true;
    return false;
  };
  double volume_change = 0;
  std::vector<char> settled(groups.size(), 0);  // no merge lowers its skewness (until the next merge)
  for (;;) {
    int g = -1;
    for (std::size_t h = 0; h < groups.size(); ++h)
      if (!settled[h] && groups[h].skewness > merge.max_skewness && (g < 0 || groups[h].skewness > groups[g].skewness))
        g = static_cast<int>(h);
    if (g < 0) break;
    std::vector<std::pair<int, int>> eg;
    directed_edges(groups[g].polygon, eg);
    int best = -1;
    Polygon best_loop;
    double best_skew = groups[g].skewness;
    for (std::size_t h = 0; h < groups.size(); ++h) {
      if (static_cast<int>(h) == g || !compatible(groups[g], groups[h])) continue;
      std::vector<std::pair<int, int>> e = eg;
      directed_edges(groups[h].polygon, e);
      const bool touching = std::any_of(e.begin() + eg.size(), e.end(), [&](const std::pair<int, int>& x) {
        return std::find(eg.begin(), eg.end(), std::make_pair(x.second, x.first)) != eg.end();
      });
      std::vector<Polygon> joined;
      if (!touching || chain_loops(e, cell.polygon[groups[h].polygon].tag, interior, joined) != 1) continue;
      const auto& loop = joined[0].vertex;
      if (!simple_loop(loop, cell.position, loop_area(cell.position, loop.data(), static_cast<int>(loop.size()))))
        continue;
      const double skew = skewness(joined[0].vertex);
      if (skew < best_skew) best = static_cast<int>(h), best_skew = skew, best_loop = std::move(joined[0]);
    }
    if (best < 0) {
      settled[g] = 1;
      continue;
    }
    Polygon& kept = cell.polygon[groups[best].polygon];
    volume_change += fan_flux(best_loop.vertex, cell.position, o) -
                     fan_flux(cell.polygon[groups[g].polygon].vertex, cell.position, o) -
                     fan_flux(kept.vertex, cell.position, o);
    kept = std::move(best_loop);
    cell.polygon[groups[g].polygon].vertex.clear();
    groups[best].skewness = best_skew;
    groups[best].facets.insert(groups[best].facets.end(), groups[g].facets.begin(), groups[g].facets.end());
    groups.erase(groups.begin() + g);
    settled.assign(groups.size(), 0);  // the merged face is a new neighbour for others
    ++merged;
  }
  cell.polygon.erase(std::remove_if(cell.polygon.begin(), cell.polygon.end(),
                                    [](const Polygon& p) { return p.vertex.empty(); }),
                     cell.polygon.end());
  return volume_change;
}

}  // namespace cvtmesh
