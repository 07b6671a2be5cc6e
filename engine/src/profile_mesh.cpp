// CGAL's constrained Delaunay mesher of a polygon: the one place CGAL's 2D
// headers are compiled.
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <map>

#include "revolution.hpp"

namespace cvtmesh {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Tds = CGAL::Triangulation_data_structure_2<CGAL::Delaunay_mesh_vertex_base_2<K>,
                                                 CGAL::Delaunay_mesh_face_base_2<K>>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds>;
using Criteria = CGAL::Delaunay_mesh_size_criteria_2<Cdt>;

}  // namespace

Profile mesh_profile(const std::vector<Eigen::Vector2d>& loop, double max_edge) {
  Cdt cdt;
  std::vector<Cdt::Vertex_handle> corner;
  for (const auto& p : loop) corner.push_back(cdt.insert(K::Point_2(p.x(), p.y())));
  for (std::size_t i = 0; i < corner.size(); ++i) cdt.insert_constraint(corner[i], corner[(i + 1) % corner.size()]);
  // Shape bound 0.125: the smallest angle at least asin(sqrt(0.125)) ~ 20.7 degrees.
  CGAL::refine_Delaunay_mesh_2(cdt, Criteria(0.125, max_edge));

  Profile profile;
  std::map<Cdt::Vertex_handle, int> index;
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) {
    index.emplace(v, static_cast<int>(profile.point.size()));
    profile.point.emplace_back(v->point().x(), v->point().y());
  }
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
    if (f->is_in_domain()) profile.triangle.push_back({index.at(f->vertex(0)), index.at(f->vertex(1)), index.at(f->vertex(2))});
  return profile;
}

}  // namespace cvtmesh
