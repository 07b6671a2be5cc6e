// The seeds of a merge (IV-D2): the junction seeds V-bar whose cells touch the
// cutting plane, their 1- and 2-neighbourhoods V1 and V2 in the Voronoi
// diagram of the concatenated seeds, and the constraint balls B_i.
#pragma once
#include <optional>
#include <vector>

#include "cvtmesh/engine/delaunay.hpp"

namespace cvtmesh {

struct Junction {
  std::vector<int> moving;          ///< V-bar, indices into the merged seeds
  std::vector<int> ring1;           ///< V1: neighbours of V-bar outside it
  std::vector<int> ring2;           ///< V2: neighbours of V1 outside V-bar and V1
  std::vector<double> ball_radius;  ///< per moving seed: radius of B_i
};

/// seeds: the concatenated seeds of both children; the cut is the plane
/// y[axis] = cut inside `parent`. band > 0 grows V-bar by that many rings of
/// Delaunay neighbours: the balls then bound only the band's outer seeds, and
/// those inside it move freely. B_i is the largest ball around seed i that
/// meets no circumsphere of a Delaunay tetrahedron without a vertex in V-bar
/// (those near V1 and V2 are the ones that can be nearest).
/// With power sites (OVT), rings are those of the power diagram and the
/// tetrahedra those of the regular triangulation carried over to the seeds
/// (the paper's combinatorially regular triangulation T, embedded): the
/// circumspheres of T stand in for the Delaunay ones as the seeds' room.
Junction find_junction(const Box& parent, const std::vector<Vec3>& seeds, int axis, double cut, int band = 0,
                       const std::optional<PowerSites>& power = std::nullopt);

}  // namespace cvtmesh
