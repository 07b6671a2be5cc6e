// Readers of VTK unstructured grids: XML .vtu with ASCII, inline binary
// (base64) or appended (raw or base64) data arrays, zlib-compressed or not,
// and legacy .vtk ASCII files (versions up to 5.1; binary legacy files are
// rejected with a clear message). Every error names the file and the line.
#pragma once
#include <string>
#include <vector>

#include "cvtmesh/engine/domain.hpp"

namespace cvtmesh {

struct VtkGrid {
  std::vector<Vec3> points;
  std::vector<long> connectivity, offsets;  ///< offsets: #cells, the end of each cell's points
  std::vector<int> types;                   ///< #cells, VTK cell types (10 tetra, 42 polyhedron)
  /// Polyhedra: per cell, its face count then each face's size and points (VTK's
  /// `faces` stream), and the end of each cell's part (-1 for other cells).
  std::vector<long> faces, face_offsets;
  std::vector<std::pair<std::string, std::vector<double>>> cell_data;  ///< one-component arrays
  /// The values of the first cell array with one of `names`, or empty.
  std::vector<double> cell_array(const std::vector<std::string>& names) const;
};

VtkGrid read_vtk_grid(const std::string& path);

/// A tetrahedral VOI from a .vtu or .vtk file: its tetrahedra, skipping
/// points, lines and polygons (other cells are an error); a cell array named region, MaterialIds or gmsh:physical gives regions.
Domain read_vtk(const std::string& path);

}  // namespace cvtmesh
