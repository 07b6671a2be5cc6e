// The volume of interest (VOI): a validated tetrahedral mesh with its
// boundary, its faces, and, when it is a convex polytope, its walls.
#pragma once
#include <array>
#include <map>
#include <string>
#include <vector>

#include "cvtmesh/engine/box_tree.hpp"
#include "cvtmesh/engine/convex_cell.hpp"
#include "cvtmesh/engine/geometry.hpp"

namespace cvtmesh {

/// A boundary triangle of the input (its three point indices) and its label.
struct SurfaceLabel {
  std::array<int, 3> triangle;
  int label;
};

class Domain {
 public:
  /// Validates and indexes a tetrahedral mesh. Throws InputError naming
  /// `source` and the offending element for: indices out of range, inverted or
  /// degenerate tetrahedra, faces shared by more than two tetrahedra or by two
  /// on the same side, a boundary that is not a closed edge-manifold surface.
  /// tets: #T by 4 point indices; region: #T material ids (empty = all 0);
  /// surface_labels: boundary triangles (any orientation) with their label;
  /// convex_walls: false keeps a convex VOI tetrahedral (no walls, see is_convex).
  Domain(std::string source, std::vector<Vec3> points, std::vector<std::array<int, 4>> tets,
         std::vector<int> region = {}, const std::vector<SurfaceLabel>& surface_labels = {},
         bool convex_walls = true);

  const std::string& source() const { return source_; }
  const std::vector<Vec3>& points() const { return point_; }
  const std::vector<std::array<int, 4>>& tets() const { return tet_; }
  const std::vector<int>& tet_region() const { return region_; }
  std::array<Vec3, 4> tet_corners(int t) const;

  /// Unique faces as sorted point triples; face ids of each tet (opposite vertex k).
  const std::vector<std::array<int, 3>>& faces() const { return face_; }
  const std::array<int, 4>& tet_faces(int t) const { return tet_face_[t]; }
  bool face_on_boundary(int f) const { return face_boundary_[f]; }
  /// Boundary triangles, oriented outwards, with their global face id.
  const std::vector<std::array<int, 3>>& boundary_triangles() const { return boundary_tri_; }
  const std::vector<int>& boundary_face_ids() const { return boundary_face_id_; }
  /// The surface label of each boundary triangle (0 where the input gave none).
  const std::vector<int>& boundary_labels() const { return boundary_label_; }
  /// Names of surface labels, where the input gave them (Gmsh physical names).
  const std::map<int, std::string>& label_names() const { return label_name_; }
  void name_labels(std::map<int, std::string> names) { label_name_ = std::move(names); }

  const Box& bounding_box() const { return bbox_; }
  double volume() const { return volume_; }
  double diagonal() const { return bbox_.diagonal(); }

  /// True when the VOI is a convex polytope with few walls, each carrying one
  /// surface label: cells are then clipped by its walls directly. `hull()` is that polytope, faces tagged wall(j).
  bool is_convex() const { return !wall_.empty(); }
  const std::vector<Plane>& walls() const { return wall_; }
  const ConvexCell& hull() const { return hull_; }
  int wall_label(int j) const { return wall_label_[j]; }

  /// Index of a tetrahedron containing y (within a relative tolerance), or -1.
  int locate(const Vec3& y) const;
  const BoxTree& tet_tree() const { return tet_tree_; }
  const BoxTree& boundary_tree() const { return boundary_tree_; }

 private:
  void validate_and_index();
  void find_walls();
  void find_labels(const std::vector<SurfaceLabel>& surface_labels);

  std::string source_;
  std::vector<Vec3> point_;
  std::vector<std::array<int, 4>> tet_;
  std::vector<int> region_;
  std::vector<std::array<int, 3>> face_;
  std::vector<std::array<int, 4>> tet_face_;
  std::vector<char> face_boundary_;
  std::vector<std::array<int, 3>> boundary_tri_;
  std::vector<int> boundary_face_id_;
  std::vector<int> boundary_label_;
  std::map<int, std::string> label_name_;
  std::vector<int> wall_label_;
  Box bbox_;
  double volume_ = 0;
  std::vector<Plane> wall_;
  ConvexCell hull_;
  BoxTree tet_tree_;
  BoxTree boundary_tree_;
};

}  // namespace cvtmesh
