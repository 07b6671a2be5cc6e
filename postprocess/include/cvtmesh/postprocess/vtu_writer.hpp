// VTK XML unstructured grid of VTK_POLYHEDRON cells (faces / faceoffsets),
// with per-cell data arrays; written to a temporary file, then renamed.
// Binary by default: little-endian arrays appended raw after the XML, each
// zlib-compressed in 1 MiB blocks (vtkZLibDataCompressor) when cvtmesh is
// built with zlib; ASCII on request.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "cvtmesh/postprocess/polymesh.hpp"

namespace cvtmesh {

struct CellArray {
  std::string name;
  std::vector<double> value;  ///< #cells
};

enum class VtuEncoding { Binary, Ascii };

void write_vtu(const std::string& path, const PolyMesh& mesh, const std::vector<CellArray>& cell_data,
               VtuEncoding encoding = VtuEncoding::Binary);

/// Whether binary VTU arrays are compressed (cvtmesh built with zlib).
bool vtu_compression_available();

}  // namespace cvtmesh
