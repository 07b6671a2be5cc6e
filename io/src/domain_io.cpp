#include "cvtmesh/io/domain_io.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "cvtmesh/engine/builtin_domains.hpp"
#include "cvtmesh/engine/error.hpp"
#include "cvtmesh/io/surface_io.hpp"
#include "cvtmesh/io/vtk_io.hpp"
#include "text_tokens.hpp"

namespace cvtmesh {

namespace {

std::string strip_extension(const std::string& path) {
  const auto dot = path.find_last_of('.');
  const auto slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return path;
  return path.substr(0, dot);
}

// Parses "name:a,b,c" arguments into exactly `n` numbers (or none).
std::vector<double> spec_numbers(const std::string& spec, std::size_t n) {
  const auto colon = spec.find(':');
  if (colon == std::string::npos) return {};
  std::vector<double> v;
  std::stringstream ss(spec.substr(colon + 1));
  std::string item;
  while (std::getline(ss, item, ',')) {
    char* end = nullptr;
    const double x = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !std::isfinite(x))
      throw InputError("domain '" + spec + "': '" + item + "' is not a number");
    v.push_back(x);
  }
  if (v.size() != n)
    throw InputError("domain '" + spec + "': expected " + std::to_string(n) + " numbers after ':'");
  return v;
}

}  // namespace

Domain read_tetgen(const std::string& path) {
  const std::string base = strip_extension(path);
  const std::string node_path = base + ".node", ele_path = base + ".ele";
  Tokens node(node_path);
  const int np_line = node.line();
  const long np = node.count("the number of points");
  const long dim = node.integer("the dimension 3");
  if (dim != 3) throw InputError(node_path + ":1: expected dimension 3, found " + std::to_string(dim));
  const long nattr = node.count("the number of point attributes", 1000);
  const long nmark = node.count("the number of boundary markers (0 or 1)", 1);
  node.check_fits(np, 4 + nattr + nmark, "the number of points", np_line);
  std::vector<Vec3> pts(np);
  long first = 0;
  for (long i = 0; i < np; ++i) {
    const long idx = node.integer("a point index");
    if (i == 0) first = idx;
    if (idx != first + i) node.fail("point index " + std::to_string(first + i));
    for (int k = 0; k < 3; ++k) pts[i][k] = node.real("a coordinate");
    for (long a = 0; a < nattr + nmark; ++a) node.real("a point attribute or marker");
  }
  if (!node.done()) node.fail("the end of the file after " + std::to_string(np) + " points");
  if (first != 0 && first != 1) throw InputError(node_path + ": point numbering must start at 0 or 1");

  Tokens ele(ele_path);
  const int nt_line = ele.line();
  const long nt = ele.count("the number of tetrahedra");
  const long corners = ele.integer("the number of nodes per tetrahedron (4 or 10)");
  if (corners != 4 && corners != 10) ele.fail("4 or 10 nodes per tetrahedron");
  const long tattr = ele.count("the number of region attributes", 1000);
  ele.check_fits(nt, 1 + corners + tattr, "the number of tetrahedra", nt_line);
  std::vector<std::array<int, 4>> tets(nt);
  std::vector<int> region(nt, 0);
  for (long t = 0; t < nt; ++t) {
    const long idx = ele.integer("a tetrahedron index");
    if (idx != first + t) ele.fail("tetrahedron index " + std::to_string(first + t));
    for (long k = 0; k < corners; ++k) {
      const int at = ele.line();
      const long v = ele.integer("a point index") - first;
      if (v < 0 || v >= np)
        throw InputError(ele_path + ":" + std::to_string(at) + ": point index " +
                         std::to_string(v + first) + " is out of range");
      if (k < 4) tets[t][k] = static_cast<int>(v);
    }
    for (long a = 0; a < tattr; ++a) {
      const double r = ele.real("a region attribute");
      if (a == 0) region[t] = static_cast<int>(std::lround(r));
    }
  }
  if (!ele.done()) ele.fail("the end of the file after " + std::to_string(nt) + " tetrahedra");
  return Domain(base + ".ele", std::move(pts), std::move(tets), std::move(region));
}

Domain read_medit(const std::string& path) {
  Tokens in(path);
  std::vector<Vec3> pts;
  std::vector<std::array<int, 4>> tets;
  std::vector<int> region;
  std::vector<SurfaceLabel> labels;
  bool have_vertices = false;
  // A 1-based vertex index, as a 0-based one.
  auto vertex = [&]() {
    const int at = in.line();
    const long v = in.integer("a vertex index");
    if (v < 1 || v > static_cast<long>(pts.size()))
      throw InputError(path + ":" + std::to_string(at) + ": vertex index " + std::to_string(v) +
                       " is out of range 1.." + std::to_string(pts.size()));
    return static_cast<int>(v - 1);
  };
  while (!in.done()) {
    const std::string key = in.word("a section keyword");
    if (key == "MeshVersionFormatted") {
      in.integer("a format version");
    } else if (key == "Dimension") {
      const long d = in.integer("the dimension 3");
      if (d != 3) throw InputError(path + ": only 3D meshes are supported (Dimension " + std::to_string(d) + ")");
    } else if (key == "Vertices") {
      const long n = in.count("the number of vertices", 100000000, 4);
      pts.resize(n);
      for (long i = 0; i < n; ++i) {
        for (int k = 0; k < 3; ++k) pts[i][k] = in.real("a vertex coordinate");
        in.integer("a vertex reference");
      }
      have_vertices = true;
    } else if (key == "Tetrahedra") {
      if (!have_vertices) in.fail("a Vertices section before Tetrahedra");
      const long n = in.count("the number of tetrahedra", 100000000, 5);
      tets.resize(n);
      region.resize(n);
      for (long t = 0; t < n; ++t) {
        for (int k = 0; k < 4; ++k) tets[t][k] = vertex();
        region[t] = static_cast<int>(in.integer("a tetrahedron reference"));
      }
    } else if (key == "Triangles") {
      // Boundary triangles carry the surface labels; the surface itself is
      // recomputed from the tetrahedra.
      if (!have_vertices) in.fail("a Vertices section before Triangles");
      const long n = in.count("the number of triangles", 100000000, 4);
      for (long t = 0; t < n; ++t) {
        SurfaceLabel s;
        for (int k = 0; k < 3; ++k) s.triangle[k] = vertex();
        s.label = static_cast<int>(in.integer("a triangle reference"));
        labels.push_back(s);
      }
    } else if (key == "Edges" || key == "Corners" || key == "Ridges" || key == "RequiredVertices") {
      // Skipped, checking its shape.
      const int per = key == "Edges" ? 3 : 1;
      const long n = in.count("the number of " + key, 100000000, per);
      for (long i = 0; i < n * per; ++i) in.integer("an integer of the " + key + " section");
    } else if (key == "End") {
      break;
    } else {
      throw InputError(path + ":" + std::to_string(in.line()) + ": unknown section '" + key + "'");
    }
  }
  if (tets.empty()) throw InputError(path + ": no Tetrahedra section");
  return Domain(path, std::move(pts), std::move(tets), std::move(region), labels);
}

Domain load_domain(const std::string& spec, const std::string& surface_switches) {
  const std::string name = spec.substr(0, spec.find(':'));
  if (name == "box") {
    const auto v = spec_numbers(spec, 6);
    Box b;
    if (!v.empty()) {
      b.lo = Vec3(v[0], v[1], v[2]);
      b.hi = Vec3(v[3], v[4], v[5]);
      if ((b.hi.array() <= b.lo.array()).any())
        throw InputError("domain '" + spec + "': the upper corner must exceed the lower one");
    }
    return make_box(b);
  }
  if (name == "torus") {
    auto v = spec_numbers(spec, 2);
    if (v.empty()) v = {1.0, 0.4};
    if (!(v[1] > 0 && v[0] > v[1])) throw InputError("domain '" + spec + "': need R > r > 0");
    return make_torus(v[0], v[1]);
  }
  if (spec == "sphere-hole") return make_sphere_hole();
  if (spec == "sphere") return make_sphere();
  if (spec == "cube20") return make_cube_grid(20);
  if (name == "strata") {
    const auto v = spec_numbers(spec, 1);
    if (!v.empty() && !(v[0] >= 1 && v[0] <= 100 && v[0] == std::floor(v[0])))
      throw InputError("domain '" + spec + "': the number of cells across the depth must be a whole number in 1..100");
    return v.empty() ? make_strata() : make_strata(static_cast<int>(v[0]));
  }
  if (has_extension(spec, ".node") || has_extension(spec, ".ele")) return read_tetgen(spec);
  if (has_extension(spec, ".mesh")) return read_medit(spec);
  if (has_extension(spec, ".msh")) return read_gmsh(spec);
  if (has_extension(spec, ".vtu") || has_extension(spec, ".vtk")) return read_vtk(spec);
  if (has_extension(spec, ".stl") || has_extension(spec, ".off") || has_extension(spec, ".obj"))
    return tetrahedralize_surface(spec, surface_switches);
  throw InputError("unknown domain '" + spec +
                   "' (expected box[:x0,y0,z0,x1,y1,z1], torus[:R,r], sphere, sphere-hole, cube20, strata[:n], "
                   "a .node/.ele/.mesh/.msh/.vtu/.vtk file or a .stl/.off/.obj surface)");
}

}  // namespace cvtmesh
