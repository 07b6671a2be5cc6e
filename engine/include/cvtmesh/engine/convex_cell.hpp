// A convex polytope cut by half-spaces: the one geometric primitive of the
// restricted Voronoi diagram (cells and their pieces are all ConvexCells).
//
// Each face remembers the plane that made it through a PlaneTag, so that
// vertices can later be named combinatorially by the planes they lie on.
#pragma once
#include <cstdint>
#include <vector>

#include "cvtmesh/engine/geometry.hpp"

namespace cvtmesh {

/// Where a face's plane comes from.
enum class PlaneKind : int { Bisector = 0, Wall = 1, TetFace = 2 };

/// A plane's identity: the neighbour seed of a bisector, the index of a wall
/// (a box side or a plane of a convex VOI), or a global face of the VOI mesh.
struct PlaneTag {
  std::int64_t packed = -1;
  static PlaneTag bisector(std::int64_t seed) { return {seed * 4 + 0}; }
  static PlaneTag wall(std::int64_t j) { return {j * 4 + 1}; }
  static PlaneTag tet_face(std::int64_t f) { return {f * 4 + 2}; }
  PlaneKind kind() const { return static_cast<PlaneKind>(packed & 3); }
  std::int64_t id() const { return packed >> 2; }
  bool operator==(PlaneTag o) const { return packed == o.packed; }
  bool operator<(PlaneTag o) const { return packed < o.packed; }
};

enum class ClipResult { Unchanged, Clipped, Vanished };

class ConvexCell {
 public:
  ConvexCell() = default;
  /// The box with walls tagged wall(first_wall + k), k = 0..5 for -x,+x,-y,+y,-z,+z.
  static ConvexCell box(const Box& b, std::int64_t first_wall = 0);
  /// A positively oriented tetrahedron; face k is opposite vertex k.
  static ConvexCell tetrahedron(const std::array<Vec3, 4>& v, const std::array<PlaneTag, 4>& face_tag);

  /// Building a cell face by face (a Voronoi cell read off its Delaunay star):
  /// start from an empty cell, add its vertices, then each face's loop,
  /// counter-clockwise seen from outside.
  void clear();
  int add_vertex(const Vec3& y);
  void add_face(const int* loop, int n, const Plane& plane, PlaneTag tag);

  /// Keeps the part where plane.eval(y) <= 0; the new face carries `tag`.
  ClipResult clip(const Plane& plane, PlaneTag tag);

  void swap(ConvexCell& other);
  bool empty() const { return face_plane_.empty(); }
  int vertex_count() const { return static_cast<int>(vertex_.size()); }
  int face_count() const { return static_cast<int>(face_plane_.size()); }
  const Vec3& vertex(int v) const { return vertex_[v]; }
  /// Face f's vertex loop, counter-clockwise seen from outside.
  const int* face_begin(int f) const { return loop_.data() + begin_[f]; }
  int face_size(int f) const { return begin_[f + 1] - begin_[f]; }
  PlaneTag face_tag(int f) const { return face_tag_[f]; }
  const Plane& face_plane(int f) const { return face_plane_[f]; }

  /// The VOI tetrahedron this piece was cut from (-1: none).
  int source() const { return source_; }
  void set_source(int tet) { source_ = tet; }

  double volume() const;
  Vec3 vertex_mean() const;
  Box bounding_box() const;

 private:
  std::vector<Vec3> vertex_;
  std::vector<int> loop_;   // face loops, concatenated
  std::vector<int> begin_;  // face f is loop_[begin_[f], begin_[f+1])
  std::vector<Plane> face_plane_;
  std::vector<PlaneTag> face_tag_;
  int source_ = -1;
};

}  // namespace cvtmesh
