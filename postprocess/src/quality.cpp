#include "cvtmesh/postprocess/quality.hpp"

#include <algorithm>
#include <cmath>

#include "cvtmesh/engine/parallel.hpp"
#include "cvtmesh/postprocess/cell_geometry.hpp"

namespace cvtmesh {

namespace {

constexpr double kTiny = 1e-300;

double degrees_between(const Vec3& a, const Vec3& b) {
  const double c = a.dot(b) / (a.norm() * b.norm() + kTiny);
  return std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / M_PI;
}

struct Accumulator {
  std::string name;
  double sum = 0, min = HUGE_VAL, max = -HUGE_VAL;
  long count = 0;
  void add(double v) {
    sum += v;
    min = std::min(min, v);
    max = std::max(max, v);
    ++count;
  }
  QualityStat stat() const {
    if (count == 0) return {name, 0, 0, 0};
    return {name, sum / count, min, max};
  }
};

}  // namespace

// OpenFOAM primitiveMeshTools::faceSkewness and boundaryFaceSkewness.
double face_skewness(const std::vector<Vec3>& points, const int* loop, int n, const Vec3& fc, const Vec3& area,
                     const Vec3& own, const Vec3* nei) {
  const Vec3 cpf = fc - own;
  Vec3 d;
  double floor;
  if (nei) {
    d = *nei - own;
    floor = 0.2 * d.norm();
  } else {
    const Vec3 normal = area / (area.norm() + kTiny);
    d = normal * normal.dot(cpf);
    floor = 0.4 * d.norm();
  }
  const Vec3 sv = cpf - (area.dot(cpf) / (area.dot(d) + 1e-150)) * d;
  const Vec3 dir = sv / (sv.norm() + 1e-150);
  double extent = floor + 1e-150;
  for (int k = 0; k < n; ++k) extent = std::max(extent, std::abs(dir.dot(points[loop[k]] - fc)));
  return sv.norm() / extent;
}

Quality assess_quality(const PolyMesh& mesh, const std::vector<Vec3>& seeds) {
  const int nc = mesh.cell_count(), nf = mesh.face_count();
  const auto moments = all_cell_moments(mesh);
  std::vector<double> size(nc);
  for (int c = 0; c < nc; ++c) size[c] = std::cbrt(std::max(moments[c].volume, 0.0));

  // Per face, in parallel, a chunk of faces at a time (so that only one
  // chunk's measures are held); each chunk is then folded into its cells'
  // extremes and the statistics in face order (deterministic).
  struct FaceQ {
    double nonortho_seed = 0, nonortho = 0, skew = 0, planarity = 0, ratio = 1, area = 0, edge = HUGE_VAL;
  };
  std::vector<double> c_nonortho_seed(nc, 0), c_nonortho(nc, 0), c_skew(nc, 0), c_planar(nc, 0), c_ratio(nc, 1),
      c_faces(nc, 0), c_g(nc), c_area(nc, HUGE_VAL), c_edge(nc, HUGE_VAL);
  Accumulator a_seed{"non_orthogonality"}, a_nonortho{"non_orthogonality_centres"}, a_skew{"skewness"},
      a_planar{"planarity"}, a_ratio{"volume_ratio"}, a_faces{"faces_per_cell"}, a_g{"G"},
      a_area{"min_face_area"}, a_edge{"min_edge_length"};
  constexpr int kChunk = 1 << 16;
  std::vector<FaceQ> fq;
  for (int first = 0; first < nf; first += kChunk) {
    const int count = std::min(kChunk, nf - first);
    fq.assign(count, FaceQ{});
    parallel_for(count, [&](std::size_t k) {
      const int f = first + static_cast<int>(k);
      const int* loop = mesh.face_begin(f);
      const int n = mesh.face_size(f);
      const Vec3 area = loop_area(mesh.points, loop, n);
      const Vec3 fc = loop_centroid(mesh.points, loop, n);
      FaceQ& q = fq[k];
      q.area = area.norm();
      const Vec3 normal = area / (q.area + kTiny);
      double diameter = 0;
      for (int j = 0; j < n; ++j) {
        if (n > 3) q.planarity = std::max(q.planarity, std::abs(normal.dot(mesh.points[loop[j]] - fc)));
        q.edge = std::min(q.edge, (mesh.points[loop[(j + 1) % n]] - mesh.points[loop[j]]).norm());
        for (int i = 0; i < j; ++i) diameter = std::max(diameter, (mesh.points[loop[i]] - mesh.points[loop[j]]).norm());
      }
      q.planarity /= diameter + kTiny;
      const int o = mesh.owner[f], nb = mesh.neighbour[f];
      if (nb >= 0) {
        const Vec3& co = moments[o].centroid;
        const Vec3& cn = moments[nb].centroid;
        q.nonortho = degrees_between(cn - co, area);
        if (!seeds.empty()) q.nonortho_seed = degrees_between(seeds[mesh.cell_seed[nb]] - seeds[mesh.cell_seed[o]], area);
        q.skew = face_skewness(mesh.points, loop, n, fc, area, co, &cn);
        const double vo = moments[o].volume, vn = moments[nb].volume;
        q.ratio = std::max(vo, vn) / (std::min(vo, vn) + kTiny);
      } else {
        q.skew = face_skewness(mesh.points, loop, n, fc, area, moments[o].centroid, nullptr);
      }
    });
    for (int k = 0; k < count; ++k) {
      const FaceQ& q = fq[k];
      const int f = first + k;
      for (const int c : {mesh.owner[f], mesh.neighbour[f]}) {
        if (c < 0) continue;
        c_faces[c] += 1;
        c_nonortho_seed[c] = std::max(c_nonortho_seed[c], q.nonortho_seed);
        c_nonortho[c] = std::max(c_nonortho[c], q.nonortho);
        c_skew[c] = std::max(c_skew[c], q.skew);
        c_planar[c] = std::max(c_planar[c], q.planarity);
        c_ratio[c] = std::max(c_ratio[c], q.ratio);
        c_area[c] = std::min(c_area[c], q.area);
        c_edge[c] = std::min(c_edge[c], q.edge);
      }
      if (mesh.neighbour[f] >= 0) {
        if (!seeds.empty()) a_seed.add(q.nonortho_seed);
        a_nonortho.add(q.nonortho);
        a_ratio.add(q.ratio);
      }
      a_skew.add(q.skew);
      a_planar.add(q.planarity);
    }
  }
  for (int c = 0; c < nc; ++c) {
    const double v = moments[c].volume;
    c_g[c] = v > 0 ? moments[c].second_moment / (3.0 * std::pow(v, 5.0 / 3.0)) : 0;
    c_area[c] /= size[c] * size[c] + kTiny;
    c_edge[c] /= size[c] + kTiny;
  }
  for (int c = 0; c < nc; ++c) {
    a_faces.add(c_faces[c]);
    a_g.add(c_g[c]);
    a_area.add(c_area[c]);
    a_edge.add(c_edge[c]);
  }
  Quality out;
  if (!seeds.empty()) out.stats.push_back(a_seed.stat());
  for (const Accumulator* a : {&a_nonortho, &a_skew, &a_planar, &a_ratio, &a_faces, &a_g, &a_area, &a_edge})
    out.stats.push_back(a->stat());
  if (!seeds.empty()) out.cell_data.push_back({"non_orthogonality", std::move(c_nonortho_seed)});
  out.cell_data.push_back({"non_orthogonality_centres", std::move(c_nonortho)});
  out.cell_data.push_back({"skewness", std::move(c_skew)});
  out.cell_data.push_back({"planarity", std::move(c_planar)});
  out.cell_data.push_back({"volume_ratio", std::move(c_ratio)});
  out.cell_data.push_back({"faces_per_cell", std::move(c_faces)});
  out.cell_data.push_back({"G", std::move(c_g)});
  out.cell_data.push_back({"min_face_area", std::move(c_area)});
  out.cell_data.push_back({"min_edge_length", std::move(c_edge)});
  return out;
}

}  // namespace cvtmesh
