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
  std::vector<char> used(mesh.points.size(), 0);
  for (int p : mesh.face_points) used[p] = 1;
  r.unused_points = static_cast<int>(std::count(used.begin(), used.end(), 0));
  if (r.unused_points > 0) problem(std::to_string(r.unused_points) + " points are used by no face");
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
  r.valid = r.open_cells == 0 && r.bad_faces == 0 && r.inverted_cells == 0 && r.unused_points == 0 && volume_ok;
  return r;
}

ShapeCheck check_shapes(const PolyMesh& mesh, double rel_tol) {
  ShapeCheck r;
  // A face between cells of two regions lies on a faceted interface, as a
  // boundary face lies on the faceted boundary: measured as those are.
  auto internal = [&](int f) {
    const int nb = mesh.neighbour[f];
    return nb >= 0 && (mesh.cell_region.empty() || mesh.cell_region[nb] == mesh.cell_region[mesh.owner[f]]);
  };
  auto problem = [&](const std::string& s) {
    if (r.problems.size() < 10) r.problems.push_back(s);
  };
  const auto faces = mesh.cell_faces();
  const auto moments = all_cell_moments(mesh);
  std::vector<double> face_warp(mesh.face_count(), 0);
  for (int c = 0; c < mesh.cell_count(); ++c) {
    const double h = std::cbrt(std::abs(moments[c].volume));
    std::vector<int> pts;
    for (int f : faces[c]) pts.insert(pts.end(), mesh.face_begin(f), mesh.face_begin(f) + mesh.face_size(f));
    std::sort(pts.begin(), pts.end());
    pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
    double concavity = 0, boundary_concavity = 0;
    for (int f : faces[c]) {
      Vec3 n = loop_area(mesh.points, mesh.face_begin(f), mesh.face_size(f));
      if (mesh.owner[f] != c) n = -n;
      n /= n.norm() + 1e-300;
      const Vec3 fc = loop_centroid(mesh.points, mesh.face_begin(f), mesh.face_size(f));
      for (int k = 0; k < mesh.face_size(f); ++k)
        face_warp[f] = std::max(face_warp[f], std::abs(n.dot(mesh.points[mesh.face_begin(f)[k]] - fc)) / h);
      double& excess = internal(f) ? concavity : boundary_concavity;
      for (int p : pts) excess = std::max(excess, n.dot(mesh.points[p] - fc) / h);
    }
    if (boundary_concavity > rel_tol) ++r.concave_boundary_cells;
    r.max_concavity = std::max(r.max_concavity, concavity);
    if (concavity > rel_tol) {
      ++r.non_convex_cells;
      problem("cell " + std::to_string(c) + " is not convex (a point " + std::to_string(concavity) +
              " cell sizes beyond an internal face's plane)");
    }
  }
  for (int f = 0; f < mesh.face_count(); ++f) {
    if (!internal(f)) {
      r.max_boundary_warp = std::max(r.max_boundary_warp, face_warp[f]);
      r.warped_boundary_faces += face_warp[f] > rel_tol;
      continue;
    }
    r.max_warp = std::max(r.max_warp, face_warp[f]);
    if (face_warp[f] > rel_tol) {
      ++r.warped_faces;
      problem("face " + std::to_string(f) + " is not planar (" + std::to_string(face_warp[f]) + " cell sizes)");
    }
  }
  std::map<std::pair<int, int>, int> edge;  // directed boundary edges
  for (int f = 0; f < mesh.face_count(); ++f) {
    if (mesh.neighbour[f] >= 0) continue;
    const int n = mesh.face_size(f);
    for (int k = 0; k < n; ++k) ++edge[{mesh.face_begin(f)[k], mesh.face_begin(f)[(k + 1) % n]}];
  }
  for (const auto& [e, uses] : edge) {
    const auto back = edge.find({e.second, e.first});
    if (uses != 1 || back == edge.end() || back->second != 1) ++r.open_boundary_edges;
  }
  if (r.open_boundary_edges > 0)
    problem(std::to_string(r.open_boundary_edges) +
            " boundary edges are not shared by two boundary faces: the boundary is not watertight "
            "(hanging faces or a gap)");
  return r;
}

}  // namespace cvtmesh
