// Volumes of revolution about the z axis, tetrahedralised without TetGen: a
// polygon of the (rho, z) half-plane is triangulated (CGAL's 2D Delaunay
// mesher), then swept through `segments` equal turns. Between two meridians
// the sweep of a triangle is a convex prism with planar faces (its side faces
// are planes whose sides are those of the triangle's edges), cut into three
// tetrahedra from its lowest-numbered vertex; quads shared by two prisms are
// split along the diagonal through their lowest-numbered vertex, so the cuts
// conform. Profile points on the axis (rho = 0) are shared by every turn.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "cvtmesh/engine/domain.hpp"

namespace cvtmesh {

struct Profile {
  std::vector<Eigen::Vector2d> point;       ///< (rho >= 0, z)
  std::vector<std::array<int, 3>> triangle;
};

/// The polygon `loop` (rho, z), triangulated with edges at most `max_edge`
/// and angles of at least 20.7 degrees; its edges may be split.
Profile mesh_profile(const std::vector<Eigen::Vector2d>& loop, double max_edge);

/// The profile swept about z in `segments` turns, point k of a ring at angle
/// 2 pi k / segments from the x axis.
Domain revolve(const Profile& profile, int segments, const std::string& name);

}  // namespace cvtmesh
