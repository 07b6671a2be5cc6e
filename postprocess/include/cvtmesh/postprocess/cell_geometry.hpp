// Areas, centroids and moments of the faces and cells of a PolyMesh. A face
// is fanned into triangles from the mean of its points, as finite-volume codes
// do (OpenFOAM's primitiveMesh), so that slightly warped faces have the same
// geometry on both sides; cells are split into tetrahedra from those fans.
#pragma once
#include <utility>
#include <vector>

#include "cvtmesh/postprocess/polymesh.hpp"

namespace cvtmesh {

/// The area vector of a point loop (length = area, direction = normal by the right-hand rule).
Vec3 loop_area(const std::vector<Vec3>& points, const int* loop, int n);
/// The area-weighted centroid of a point loop.
Vec3 loop_centroid(const std::vector<Vec3>& points, const int* loop, int n);

/// Cancels directed edges used both ways (the seams between pieces of one
/// face) and chains the rest into loops, each from an unused edge as far as
/// edges continue it.
std::vector<std::vector<int>> rim_loops(const std::vector<std::pair<int, int>>& edges);
/// Whether a loop, seen along its area vector, is a simple polygon: no two
/// edges that are not neighbours cross or touch.
bool simple_loop(const std::vector<int>& loop, const std::vector<Vec3>& position, const Vec3& area);

struct CellMoments {
  double volume = 0;
  Vec3 centroid = Vec3::Zero();
  double second_moment = 0;  ///< int |y - centroid|^2 dy
};

/// faces: the cell's faces; outward[k]: whether faces[k]'s loop is oriented out of the cell.
CellMoments cell_moments(const PolyMesh& mesh, const std::vector<int>& faces, const std::vector<char>& outward);
/// The moments of every cell.
std::vector<CellMoments> all_cell_moments(const PolyMesh& mesh);

}  // namespace cvtmesh
