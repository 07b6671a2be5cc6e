#include "cvtmesh/postprocess/mesh_check.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "cvtmesh/postprocess/cell_geometry.hpp"

namespace cvtmesh {

MeshCheck check_mesh(const PolyMesh& mesh, double expected_volume, double rel_tol) {
  MeshCheck r;
  auto problem = [&](const std::string& s) {
    if (r.problems.size() < 10) r.problems.push_back(s);
  };
  for (int f = 0; f < mesh.face_count(); ++f) {
    std::vector<int> pts(mesh.face_begin(f), mesh.face_begin(f) + mesh.face_size(f));
    std::sort(pts.begin(), pts.end());
    if (pts.size() < 3 || std::adjacent_find(pts.begin(), pts.end()) != pts.end()) {
      ++r.bad_faces;
      problem("face " + std::to_string(f) + " has fewer than 3 distinct points");
    }
  }
  const auto faces = mesh.cell_faces();
  r.cell_volume.assign(mesh.cell_count(), 0);
  for (int c = 0; c < mesh.cell_count(); ++c) {
    std::map<std::pair<int, int>, int> edge;  // directed edge -> uses
    std::vector<char> outward(faces[c].size());
    for (std::size_t k = 0; k < faces[c].size(); ++k) outward[k] = mesh.owner[faces[c][k]] == c;
    const double vol = cell_moments(mesh, faces[c], outward).volume;
    for (int f : faces[c]) {
      const bool flip = mesh.owner[f] != c;
      const int n = mesh.face_size(f);
      std::vector<int> loop(mesh.face_begin(f), mesh.face_begin(f) + n);
      if (flip) std::reverse(loop.begin(), loop.end());
      for (int k = 0; k < n; ++k) ++edge[{loop[k], loop[(k + 1) % n]}];
    }
    bool closed = !faces[c].empty();
    for (const auto& [e, uses] : edge) {
      const auto back = edge.find({e.second, e.first});
      if (uses != 1 || back == edge.end() || back->second != 1) closed = false;
    }
    if (!closed) {
      ++r.open_cells;
      problem("cell " + std::to_string(c) + " (seed " + std::to_string(mesh.cell_seed[c]) + ") is not closed");
    }
    if (!(vol > 0)) {
      ++r.inverted_cells;
      problem("cell " + std::to_string(c) + " has non-positive volume");
    }
    r.cell_volume[c] = vol;
    r.total_volume += vol;
  }
  bool volume_ok = true;
  if (expected_volume >= 0 && std::abs(r.total_volume - expected_volume) > rel_tol * expected_volume) {
    volume_ok = false;
    std::ostringstream s;
    s.precision(17);
    s << "cell volumes sum to " << r.total_volume << ", expected " << expected_volume;
    problem(s.str());
  }
  r.valid = r.open_cells == 0 && r.bad_faces == 0 && r.inverted_cells == 0 && volume_ok;
  return r;
}

}  // namespace cvtmesh
