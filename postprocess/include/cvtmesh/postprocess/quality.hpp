// Finite-volume quality of a PolyMesh, per face and per cell, with the
// definitions finite-volume codes use (OpenFOAM's checkMesh for skewness and
// non-orthogonality), so that the report predicts what a solver will see.
#pragma once
#include <string>
#include <vector>

#include "cvtmesh/postprocess/cell_array.hpp"
#include "cvtmesh/postprocess/polymesh.hpp"

namespace cvtmesh {

struct QualityStat {
  std::string name;
  double mean = 0, min = 0, max = 0;
};

struct Quality {
  /// In this order: non_orthogonality (degrees, internal faces: the angle
  /// between the owner -> neighbour seed vector and the face normal; 0 for an
  /// exact Voronoi facet), non_orthogonality_centres (the same with cell
  /// centroids, as checkMesh), skewness (checkMesh's, all faces), planarity
  /// (largest distance of a face's points from its plane / the face's
  /// diameter; 0 for triangles),
  /// volume_ratio (larger / smaller cell volume across internal faces),
  /// faces_per_cell, G (the normalised second moment (1/3) int |y - c|^2 / V^(5/3)),
  /// min_face_area (a cell's smallest face / V^(2/3)), min_edge_length (a cell's
  /// shortest edge / V^(1/3)).
  std::vector<QualityStat> stats;
  /// The per-cell values: the largest over a cell's faces for face measures.
  std::vector<CellArray> cell_data;
};

/// checkMesh's skewness of a face (loop of n point indices, centre fc, area
/// vector): the distance from its centre to where the line between the cell
/// centres crosses it, over the face's extent that way. A boundary face
/// (nei = nullptr) uses the owner centre's projection onto the face instead.
double face_skewness(const std::vector<Vec3>& points, const int* loop, int n, const Vec3& fc, const Vec3& area,
                     const Vec3& own, const Vec3* nei);

/// seeds: the seeds the cells belong to (mesh.cell_seed indexes them); when
/// empty (a mesh read from a file), the seed-based non-orthogonality is left out.
Quality assess_quality(const PolyMesh& mesh, const std::vector<Vec3>& seeds);

}  // namespace cvtmesh
