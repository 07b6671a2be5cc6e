// VTK XML unstructured grid of VTK_POLYHEDRON cells (faces / faceoffsets),
// or of tetrahedra, with per-cell data arrays; written to a temporary file, then renamed.
// Binary by default: little-endian arrays appended raw after the XML, each
// zlib-compressed in 1 MiB blocks (vtkZLibDataCompressor) when cvtmesh is
// built with zlib; ASCII on request.
#pragma once
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "cvtmesh/postprocess/cell_array.hpp"
#include "cvtmesh/postprocess/polymesh.hpp"

namespace cvtmesh {

enum class VtuEncoding { Binary, Ascii };

void write_vtu(const std::string& path, const PolyMesh& mesh, const std::vector<CellArray>& cell_data,
               VtuEncoding encoding = VtuEncoding::Binary);

/// Tetrahedra (VTK_TETRA, positively oriented) of the points, encoded as write_vtu.
void write_tetrahedra_vtu(const std::string& path, const std::vector<Vec3>& points,
                          const std::vector<std::array<int, 4>>& tetrahedra, const std::vector<CellArray>& cell_data,
                          VtuEncoding encoding = VtuEncoding::Binary);

/// Whether binary VTU arrays are compressed (cvtmesh built with zlib).
bool vtu_compression_available();

}  // namespace cvtmesh
