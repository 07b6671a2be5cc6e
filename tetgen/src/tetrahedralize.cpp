#include "cvtmesh/tetgen/tetrahedralize.hpp"

#include <tetgen.h>

#include <vector>

#include "cvtmesh/engine/error.hpp"

namespace cvtmesh {

Domain tetrahedralize(const Surface& surface, const std::string& switches, const std::string& name) {
  tetgenio in, out;
  in.firstnumber = 0;
  in.numberofpoints = static_cast<int>(surface.point.size());
  in.pointlist = new REAL[3 * in.numberofpoints];
  for (int i = 0; i < in.numberofpoints; ++i)
    for (int k = 0; k < 3; ++k) in.pointlist[3 * i + k] = surface.point[i][k];
  in.numberoffacets = static_cast<int>(surface.facet.size());
  in.facetlist = new tetgenio::facet[in.numberoffacets];
  for (int f = 0; f < in.numberoffacets; ++f) {
    tetgenio::facet& fc = in.facetlist[f];
    tetgenio::init(&fc);
    fc.numberofpolygons = 1;
    fc.polygonlist = new tetgenio::polygon[1];
    tetgenio::init(&fc.polygonlist[0]);
    const auto& loop = surface.facet[f];
    fc.polygonlist[0].numberofvertices = static_cast<int>(loop.size());
    fc.polygonlist[0].vertexlist = new int[loop.size()];
    for (std::size_t k = 0; k < loop.size(); ++k) fc.polygonlist[0].vertexlist[k] = loop[k];
  }
  const bool labelled = !surface.label.empty();
  if (labelled) {
    in.facetmarkerlist = new int[in.numberoffacets];
    for (int f = 0; f < in.numberoffacets; ++f) in.facetmarkerlist[f] = surface.label[f];
  }
  std::vector<char> sw(switches.begin(), switches.end());
  sw.push_back('Q');
  sw.push_back('\0');
  try {
    ::tetrahedralize(sw.data(), &in, &out);
  } catch (...) {
    throw InputError(name + ": TetGen failed to tetrahedralise the surface");
  }
  std::vector<Vec3> pts(out.numberofpoints);
  for (int i = 0; i < out.numberofpoints; ++i)
    pts[i] = Vec3(out.pointlist[3 * i], out.pointlist[3 * i + 1], out.pointlist[3 * i + 2]);
  std::vector<std::array<int, 4>> tets(out.numberoftetrahedra);
  for (int t = 0; t < out.numberoftetrahedra; ++t)
    for (int k = 0; k < 4; ++k) tets[t][k] = out.tetrahedronlist[out.numberofcorners * t + k];
  // TetGen's corner order is the opposite of ours (its tets have negative
  // volume in our convention): swap two corners.
  for (auto& t : tets) {
    const double v = tet_volume(pts[t[0]], pts[t[1]], pts[t[2]], pts[t[3]]);
    if (v < 0) std::swap(t[2], t[3]);
  }
  std::vector<SurfaceLabel> labels;
  if (labelled && out.trifacemarkerlist)
    for (int f = 0; f < out.numberoftrifaces; ++f)
      labels.push_back({{out.trifacelist[3 * f], out.trifacelist[3 * f + 1], out.trifacelist[3 * f + 2]},
                        out.trifacemarkerlist[f]});
  Domain d(name, std::move(pts), std::move(tets), {}, labels);
  d.name_labels(surface.label_name);
  return d;
}

}  // namespace cvtmesh
