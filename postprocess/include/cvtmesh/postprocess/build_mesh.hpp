// From a restricted diagram to a PolyMesh. Vertices are named by the planes
// they lie on (seeds, walls, VOI faces/edges/points): two cells that share a
// vertex compute the same name, so faces glue exactly, with no tolerance.
// Pieces of one cell in a general VOI are joined: faces on inner VOI faces
// vanish, bisector faces are merged and lose the vertices that inner VOI
// faces introduced.
#pragma once
#include <optional>
#include <vector>

#include "cvtmesh/engine/delaunay.hpp"
#include "cvtmesh/engine/region.hpp"
#include "cvtmesh/engine/subdomain.hpp"
#include "cvtmesh/postprocess/polymesh.hpp"

namespace cvtmesh {

/// Merging of the skewed boundary faces a cell gets where it barely reaches
/// across a bend of a faceted curved surface. Such a face is small and far
/// from its cell's centre, so finite-volume codes see it as highly skewed
/// (checkMesh divides the centre's lateral offset by the face's extent).
/// Merged with a neighbouring boundary face of the same cell, it becomes part
/// of one slightly warped face; points stay where they are, only the face's
/// fan spans the bend, so the mesh's volume differs from the VOI's by
/// PolyMesh::merge_volume.
struct BoundaryMerge {
  double max_skewness = 0;    ///< merge boundary faces more skewed than this (checkMesh's measure); 0 = off
  double feature_angle = 30;  ///< merge only across bends of at most this many degrees
  /// The limit an OpenFOAM case gets unless told otherwise: checkMesh fails
  /// boundary skewness above 4, and faceted curved VOIs exceed it unmerged.
  static constexpr double openfoam_skewness = 2.5;
  /// Throws InputError for a negative or infinite limit or an angle outside [0, 90).
  void validate() const;
};

/// seeds: N points. Returns one cell per seed whose restricted cell is not
/// empty: of the seeds' Voronoi diagram, or of the power diagram of `power`
/// (one site per seed; CellEnergy::power_sites).
PolyMesh build_mesh(const Region& region, const std::vector<Vec3>& seeds, const BoundaryMerge& merge = {},
                    std::optional<PowerSites> power = std::nullopt);

/// A VOI meshed region by region (Test 3): seed i belongs to parts[seed_part[i]]
/// and its cell is that of the Voronoi diagram of its part's seeds within the
/// part. No cell crosses an interface; on each interface triangle the two
/// sides' faces are refined into common faces (see interface_faces.hpp), so
/// the union is conforming. Cells carry their part's region id.
PolyMesh build_mesh_by_region(const std::vector<SubDomain>& parts, const std::vector<Vec3>& seeds,
                              const std::vector<int>& seed_part, const BoundaryMerge& merge = {});

}  // namespace cvtmesh
