#include "cvtmesh/engine/vertex_faces.hpp"

namespace cvtmesh {

void VertexFaces::build(const ConvexCell& piece) {
  const int nv = piece.vertex_count();
  count_.assign(nv, 0);
  faces_.resize(static_cast<std::size_t>(nv) * kMaxFaces);
  for (int f = 0; f < piece.face_count(); ++f)
    for (const int* v = piece.face_begin(f); v != piece.face_begin(f) + piece.face_size(f); ++v)
      if (count_[*v] < kMaxFaces) faces_[static_cast<std::size_t>(*v) * kMaxFaces + count_[*v]++] = f;
}

}  // namespace cvtmesh
