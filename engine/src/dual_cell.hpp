// A convex cell kept as its dual while it is cut: its planes, and each vertex
// as the three planes that meet there, in order around it. A cut removes the
// vertices beyond the plane and links a fan of new vertices to the ones it
// keeps, without rebuilding the faces as ConvexCell::clip does; it is made
// for the many cuts of a cell built from its nearest seeds (Ray et al. 2018,
// "Meshless Voronoi on the GPU", keep cells the same way). to_convex_cell
// gives the cell as the faces the energies integrate.
//
// Vertex (a, b, c) lists its planes so that the edge leaving it along planes
// a and b is, on face a, the one after it counter-clockwise seen from
// outside; the vertex at the other end of that edge lists (b, a, .).
#pragma once
#include <cstdint>
#include <vector>

#include "cvtmesh/engine/convex_cell.hpp"

namespace cvtmesh {

class DualCell {
 public:
  /// The most planes (walls and bisectors) that may ever cut one cell.
  static constexpr int kMaxPlanes = 128;

  /// The dual of `start`; false where a vertex of it is not on exactly three
  /// faces, or it has more than kMaxPlanes faces.
  bool build(const ConvexCell& start);
  /// Starts again from `start` (a built DualCell), reusing this one's storage.
  void assign(const DualCell& start);

  /// As ConvexCell::clip (the same tolerance decides which vertices are on the
  /// plane). Where rounding makes the vertices beyond the plane other than
  /// one disc, or the planes exceed kMaxPlanes, the cell is left unusable and
  /// failed() is true.
  ClipResult clip(const Plane& plane, PlaneTag tag);
  bool failed() const { return failed_; }
  bool empty() const { return vertex_.empty(); }
  /// max |v - x|^2 over the vertices v.
  double radius2(const Vec3& x) const;
  /// The cell as faces with their loops, planes and tags.
  void to_convex_cell(ConvexCell& out) const;

 private:
  struct Vertex {
    Vec3 point;
    std::int16_t plane[3];
  };
  std::int16_t& edge(int a, int b) { return edge_[a * kMaxPlanes + b]; }
  std::int16_t edge(int a, int b) const { return edge_[a * kMaxPlanes + b]; }
  void link(int v);
  int add_vertex(int a, int b, int c, const Vec3& point);
  void refresh_reach();
  /// Does v list planes a and b in that order?
  static bool lists(const Vertex& v, int a, int b);

  std::vector<Plane> plane_;
  std::vector<PlaneTag> tag_;
  std::vector<Vertex> vertex_;
  // edge(a, b): the vertex that lists planes a and b in that order (entries
  // of pairs no vertex lists are stale, never read).
  std::vector<std::int16_t> edge_;
  double reach_ = 0;  // the largest coordinate of a vertex (the clipping tolerance's scale)
  bool failed_ = false;
};

}  // namespace cvtmesh
