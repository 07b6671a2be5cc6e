#include "cvtmesh/postprocess/boundary_facets.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "cvtmesh/engine/tolerances.hpp"

namespace cvtmesh {

// Flood fill over edge-adjacent triangles of the first one's label and plane.
BoundaryFacets::BoundaryFacets(const Domain& domain) {
  const auto& tri = domain.boundary_triangles();
  const auto& labels = domain.boundary_labels();
  const auto& point = domain.points();
  const int nb = static_cast<int>(tri.size());
  std::map<std::pair<int, int>, int> tri_of_edge;  // directed edge -> boundary triangle
  std::vector<Vec3> normal(nb);
  for (int i = 0; i < nb; ++i) {
    const auto& t = tri[i];
    normal[i] = (point[t[1]] - point[t[0]]).cross(point[t[2]] - point[t[0]]).normalized();
    for (int k = 0; k < 3; ++k) tri_of_edge[{t[k], t[(k + 1) % 3]}] = i;
  }
  const double diag = domain.diagonal();
  std::vector<int> facet(nb, -1);
  for (int s = 0; s < nb; ++s) {
    if (facet[s] >= 0) continue;
    const int id = count();
    label_.push_back(labels[s]);
    normal_.push_back(normal[s]);
    facet[s] = id;
    std::vector<int> stack = {s};
    while (!stack.empty()) {
      const int t = stack.back();
      stack.pop_back();
      for (int k = 0; k < 3; ++k) {
        const int o = tri_of_edge.at({tri[t][(k + 1) % 3], tri[t][k]});
        if (facet[o] >= 0 || labels[o] != labels[s]) continue;
        bool flat = (normal[o] - normal[s]).norm() < tol::coplanar_rel;
        for (int v : tri[o]) flat = flat && std::abs(normal[s].dot(point[v] - point[tri[s][0]])) < tol::coplanar_rel * diag;
        if (!flat) continue;
        facet[o] = id;
        stack.push_back(o);
      }
    }
  }
  face_facet_.assign(domain.faces().size(), -1);
  for (int i = 0; i < nb; ++i) face_facet_[domain.boundary_face_ids()[i]] = facet[i];
  crease_point_.assign(point.size(), 0);
  for (const auto& [e, i] : tri_of_edge)  // in order, so crease_edge_ is sorted
    if (e.first < e.second && facet[i] != facet[tri_of_edge.at({e.second, e.first})]) {
      crease_edge_.push_back(e);
      crease_point_[e.first] = crease_point_[e.second] = 1;
    }
}

bool BoundaryFacets::is_crease(int a, int b) const {
  return std::binary_search(crease_edge_.begin(), crease_edge_.end(), std::make_pair(std::min(a, b), std::max(a, b)));
}

}  // namespace cvtmesh
