#include "cvtmesh/engine/subdomain.hpp"

#include <algorithm>
#include <map>

#include "cvtmesh/engine/error.hpp"

namespace cvtmesh {

std::vector<int> region_ids(const Domain& whole) {
  std::vector<int> ids = whole.tet_region();
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  return ids;
}

namespace {

// The domain of a region's tetrahedra, points renumbered in order of first use.
Domain region_domain(const Domain& whole, int region, const std::map<std::array<int, 3>, int>& whole_face,
                     std::vector<int>& point_map) {
  std::vector<int> local(whole.points().size(), -1);
  std::vector<Vec3> points;
  std::vector<std::array<int, 4>> tets;
  for (std::size_t t = 0; t < whole.tets().size(); ++t) {
    if (whole.tet_region()[t] != region) continue;
    std::array<int, 4> tet{};
    for (int k = 0; k < 4; ++k) {
      int& id = local[whole.tets()[t][k]];
      if (id < 0) id = static_cast<int>(points.size()), points.push_back(whole.points()[whole.tets()[t][k]]),
                  point_map.push_back(whole.tets()[t][k]);
      tet[k] = id;
    }
    tets.push_back(tet);
  }
  if (tets.empty()) throw InputError(whole.source() + ": region " + std::to_string(region) + " has no tetrahedra");
  // Labels by the whole VOI's boundary triangles; an interface triangle gets
  // -1 - its face id in the whole VOI, a label no input triangle has.
  std::vector<int> outer_label(whole.faces().size(), 0);
  for (std::size_t i = 0; i < whole.boundary_face_ids().size(); ++i)
    outer_label[whole.boundary_face_ids()[i]] = whole.boundary_labels()[i];
  std::vector<SurfaceLabel> labels;
  for (const auto& tet : tets)
    for (const auto& tri : std::array<std::array<int, 3>, 4>{{{tet[1], tet[2], tet[3]},
                                                              {tet[0], tet[3], tet[2]},
                                                              {tet[0], tet[1], tet[3]},
                                                              {tet[0], tet[2], tet[1]}}}) {
      std::array<int, 3> g = {point_map[tri[0]], point_map[tri[1]], point_map[tri[2]]};
      std::sort(g.begin(), g.end());
      const int f = whole_face.at(g);
      labels.push_back({tri, whole.face_on_boundary(f) ? outer_label[f] : -1 - f});
    }
  Domain d(whole.source() + " (region " + std::to_string(region) + ")", std::move(points), std::move(tets), {},
           labels, false);
  d.name_labels(whole.label_names());
  return d;
}

}  // namespace

SubDomain subdomain(const Domain& whole, int region) {
  std::map<std::array<int, 3>, int> whole_face;
  for (std::size_t f = 0; f < whole.faces().size(); ++f) whole_face[whole.faces()[f]] = static_cast<int>(f);
  std::vector<int> point_map;
  Domain d = region_domain(whole, region, whole_face, point_map);
  std::vector<int> face(d.faces().size());
  std::vector<char> interface(d.faces().size(), 0);
  for (std::size_t f = 0; f < d.faces().size(); ++f) {
    std::array<int, 3> g;
    for (int k = 0; k < 3; ++k) g[k] = point_map[d.faces()[f][k]];
    std::sort(g.begin(), g.end());
    face[f] = whole_face.at(g);
    interface[f] = d.face_on_boundary(static_cast<int>(f)) && !whole.face_on_boundary(face[f]);
  }
  return SubDomain{region, std::move(d), std::move(point_map), std::move(face), std::move(interface)};
}

}  // namespace cvtmesh
