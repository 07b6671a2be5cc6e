// The built-in volumes of interest of the paper's test cases.
#pragma once
#include "cvtmesh/engine/domain.hpp"

namespace cvtmesh {

/// The box [lo, hi] as a grid of nearly cubic cells of six tetrahedra each (about `tets`).
Domain make_box(const Box& box, int tets = 3000);
/// Torus around the z axis, major radius R, minor radius r (TetGen).
Domain make_torus(double R, double r, int tets = 4000);
/// Test 2: the unit sphere drilled along z by a cylinder of radius `hole` (TetGen).
Domain make_sphere_hole(double hole = 0.3);
/// A ball of the given radius about the origin (TetGen), the VOI of OVT's Fig. 10.
Domain make_sphere(double radius = 1, int tets = 6000);
/// Test 5: [0,1]^3 split into n^3 hexahedra, each split into 6 tetrahedra (Kuhn).
Domain make_cube_grid(int n = 20);
/// Test 3's stand-in for the paper's (unpublished) geological model: the box
/// [0,2]^2 x [0,1] in three strata, regions 1, 2, 3 from the bottom, between
/// two smooth non-planar horizons; a grid of 2n x 2n x n cells of six tetrahedra.
Domain make_strata(int cells = 12);

}  // namespace cvtmesh
