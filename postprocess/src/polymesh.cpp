#include "cvtmesh/postprocess/polymesh.hpp"

namespace cvtmesh {

std::vector<std::vector<int>> PolyMesh::cell_faces() const {
  std::vector<std::vector<int>> faces(cell_count());
  for (int f = 0; f < face_count(); ++f) {
    faces[owner[f]].push_back(f);
    if (neighbour[f] >= 0) faces[neighbour[f]].push_back(f);
  }
  return faces;
}

}  // namespace cvtmesh
