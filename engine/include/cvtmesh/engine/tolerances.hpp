// Every tolerance of cvtmesh, each relative to a length scale it names.
#pragma once

namespace cvtmesh::tol {

/// A vertex within this fraction of the domain diagonal from a cutting plane
/// counts as lying on it: clipping keeps it and creates no sliver vertex.
constexpr double clip_rel = 1e-12;

/// Two adjacent Voronoi vertices closer than this fraction of the seeds'
/// reach (largest coordinate plus extent) are taken for one: their cells are
/// clipped, which merges them, rather than read off the triangulation. It is
/// far above the distance at which clipping merges vertices (about 2 clip_rel
/// of the largest coordinate), so that both ways give a cell the same vertices.
constexpr double dual_vertex_rel = 1e-9;

/// Three planes whose unit normals span a parallelepiped of less than this
/// volume are taken for not meeting in a point: a degenerate vertex's corner
/// (cell_motion.hpp) on them is not moved by them.
constexpr double corner_planes_rel = 1e-9;

/// Boundary triangles closer than this fraction of the domain diagonal to a
/// Voronoi cell are treated as touching it (the cell is clipped by the VOI).
constexpr double touch_rel = 1e-10;

/// Two boundary planes whose unit normals and offsets agree to this relative
/// precision are one plane of a convex VOI.
constexpr double coplanar_rel = 1e-9;

/// A tetrahedron whose volume is below this fraction of diagonal^3 is degenerate.
constexpr double degenerate_tet_rel = 1e-14;

/// Diagonal blocks of the preconditioner below this fraction of their trace
/// are regularised before inversion.
constexpr double hessian_floor_rel = 1e-10;

}  // namespace cvtmesh::tol
