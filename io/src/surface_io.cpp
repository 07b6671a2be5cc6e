#include "cvtmesh/io/surface_io.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <fstream>
#include <map>

#include "cvtmesh/engine/error.hpp"
#ifdef CVTMESH_WITH_TETGEN
#include "cvtmesh/tetgen/tetrahedralize.hpp"
#endif
#include "text_tokens.hpp"

namespace cvtmesh {

namespace {

// Builds a Surface, merging points with identical coordinates and keeping
// the line each facet came from for error messages.
struct Builder {
  Surface surface;
  std::vector<int> facet_line;
  std::map<std::array<double, 3>, int> index;

  int point(const Vec3& p) {
    const auto [it, fresh] = index.emplace(std::array<double, 3>{p.x(), p.y(), p.z()}, static_cast<int>(surface.point.size()));
    if (fresh) surface.point.push_back(p);
    return it->second;
  }
  void facet(std::vector<int> loop, int label, int line) {
    surface.facet.push_back(std::move(loop));
    surface.label.push_back(label);
    facet_line.push_back(line);
  }
};

void check_closed(const std::string& path, const Builder& b) {
  const Surface& s = b.surface;
  if (s.facet.size() < 4) throw InputError(path + ": a closed surface needs at least 4 facets");
  std::map<std::pair<int, int>, int> edge;  // directed edge -> facet
  for (std::size_t f = 0; f < s.facet.size(); ++f) {
    const auto& l = s.facet[f];
    const std::string at = path + ":" + (b.facet_line[f] > 0 ? std::to_string(b.facet_line[f]) + ": " : " ");
    std::vector<int> sorted = l;
    std::sort(sorted.begin(), sorted.end());
    if (l.size() < 3 || std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
      throw InputError(at + "facet " + std::to_string(f + 1) + " has fewer than 3 distinct points");
    Vec3 normal = Vec3::Zero();
    for (std::size_t k = 0; k < l.size(); ++k) normal += s.point[l[k]].cross(s.point[l[(k + 1) % l.size()]]);
    if (normal.norm() == 0) throw InputError(at + "facet " + std::to_string(f + 1) + " has zero area");
    for (std::size_t k = 0; k < l.size(); ++k) {
      const auto [it, fresh] = edge.emplace(std::make_pair(l[k], l[(k + 1) % l.size()]), static_cast<int>(f));
      if (!fresh)
        throw InputError(at + "facet " + std::to_string(f + 1) + " and facet " + std::to_string(it->second + 1) +
                         " run the same way along an edge: the surface is not consistently oriented or not manifold");
    }
  }
  for (const auto& [e, f] : edge)
    if (!edge.count({e.second, e.first}))
      throw InputError(path + ":" + (b.facet_line[f] > 0 ? std::to_string(b.facet_line[f]) + ": " : " ") +
                       "the surface is open at an edge of facet " + std::to_string(f + 1) +
                       " (no facet on its other side)");
}

Surface read_stl(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file");
  std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (data.empty()) throw InputError(path + ": file is empty");
  Builder b;
  std::uint32_t n = 0;
  if (data.size() >= 84) std::memcpy(&n, data.data() + 80, 4);
  const bool binary = data.size() >= 84 && data.size() == 84 + 50ull * n;
  if (binary) {
    for (std::uint32_t t = 0; t < n; ++t) {
      const char* rec = data.data() + 84 + 50ull * t + 12;  // skip the normal
      std::vector<int> loop;
      for (int k = 0; k < 3; ++k) {
        float x[3];
        std::memcpy(x, rec + 12 * k, 12);
        const Vec3 p(x[0], x[1], x[2]);
        if (!p.allFinite()) throw InputError(path + ": triangle " + std::to_string(t + 1) + " has a non-finite coordinate");
        loop.push_back(b.point(p));
      }
      b.facet(loop, 0, 0);
    }
    b.surface.label.clear();
    check_closed(path, b);
    return b.surface;
  }
  if (data.compare(0, 5, "solid") != 0)
    throw InputError(path + ":1: expected 'solid' (ASCII STL) or a binary STL of 84 + 50 n bytes");
  Tokens t(path, false);
  int solids = 0;
  while (!t.done()) {
    if (t.word("'solid'") != "solid") t.fail("'solid'");
    ++solids;
    std::string name;
    while (!t.done() && t.peek() != "facet" && t.peek() != "endsolid") name += (name.empty() ? "" : " ") + t.word("a name");
    if (!name.empty()) b.surface.label_name[solids] = name;
    while (t.peek() == "facet") {
      const int line = t.line();
      t.word("'facet'");
      if (t.word("'normal'") != "normal") t.fail("'normal'");
      for (int k = 0; k < 3; ++k) t.real("a normal component");
      if (t.word("'outer'") != "outer") t.fail("'outer'");
      if (t.word("'loop'") != "loop") t.fail("'loop'");
      std::vector<int> loop;
      while (t.peek() == "vertex") {
        t.word("'vertex'");
        Vec3 p;
        for (int k = 0; k < 3; ++k) p[k] = t.real("a vertex coordinate");
        loop.push_back(b.point(p));
      }
      if (t.word("'endloop'") != "endloop") t.fail("'endloop'");
      if (t.word("'endfacet'") != "endfacet") t.fail("'endfacet'");
      b.facet(loop, solids, line);
    }
    if (t.word("'endsolid' or 'facet'") != "endsolid") t.fail("'endsolid'");
    // The name after endsolid is optional and repeats the solid's.
    while (!t.done() && t.peek() != "solid") t.word("a name");
  }
  if (solids == 1) {  // one solid: one unnamed surface
    b.surface.label.assign(b.surface.facet.size(), 0);
    b.surface.label_name.clear();
  }
  check_closed(path, b);
  return b.surface;
}

Surface read_off(const std::string& path) {
  Tokens t(path);
  const std::string head = t.word("'OFF'");
  if (head != "OFF") t.fail("'OFF'");
  const long nv = t.count("the number of vertices"), nf = t.count("the number of faces");
  t.count("the number of edges");
  Builder b;
  std::vector<int> id(nv);
  for (long i = 0; i < nv; ++i) {
    Vec3 p;
    for (int k = 0; k < 3; ++k) p[k] = t.real("a vertex coordinate");
    id[i] = b.point(p);
  }
  for (long f = 0; f < nf; ++f) {
    const int line = t.line();
    const long n = t.count("the number of points of a face", 1000000);
    std::vector<int> loop;
    for (long k = 0; k < n; ++k) {
      const int at = t.line();
      const long v = t.integer("a vertex index");
      if (v < 0 || v >= nv)
        throw InputError(path + ":" + std::to_string(at) + ": vertex index " + std::to_string(v) +
                         " is out of range 0.." + std::to_string(nv - 1));
      loop.push_back(id[v]);
    }
    // Optional colour values up to the end of the line.
    while (!t.done() && t.line() == line) t.real("a colour value");
    b.facet(loop, 0, line);
  }
  if (!t.done()) t.fail("the end of the file after " + std::to_string(nf) + " faces");
  b.surface.label.clear();
  check_closed(path, b);
  return b.surface;
}

Surface read_obj(const std::string& path) {
  Tokens t(path);
  Builder b;
  std::vector<int> id;
  std::map<std::string, int> group;
  int label = 0;
  while (!t.done()) {
    const int number = t.line();
    const std::vector<std::string> words = t.line_words();
    const std::string& key = words[0];
    const std::string at = path + ":" + std::to_string(number) + ": ";
    if (key == "v") {
      Vec3 p;
      for (int k = 0; k < 3; ++k)
        if (words.size() < 4 || !parse_number(words[k + 1], p[k])) throw InputError(at + "expected 'v x y z'");
      id.push_back(b.point(p));
    } else if (key == "f") {
      std::vector<int> loop;
      for (std::size_t w = 1; w < words.size(); ++w) {
        const std::string& item = words[w];
        char* end = nullptr;
        const long v = std::strtol(item.c_str(), &end, 10);
        if (end == item.c_str() || (*end != '\0' && *end != '/')) throw InputError(at + "expected a vertex index, found '" + item + "'");
        const long k = v > 0 ? v - 1 : static_cast<long>(id.size()) + v;  // negative: relative to the end
        if (v == 0 || k < 0 || k >= static_cast<long>(id.size()))
          throw InputError(at + "vertex index " + std::to_string(v) + " is out of range");
        loop.push_back(id[k]);
      }
      b.facet(loop, label, number);
    } else if (key == "g" || key == "o") {
      std::string name;
      for (std::size_t w = 1; w < words.size(); ++w) name += (name.empty() ? "" : " ") + words[w];
      if (name.empty()) {
        label = 0;
        continue;
      }
      const auto [it, fresh] = group.emplace(name, static_cast<int>(group.size()) + 1);
      label = it->second;
      b.surface.label_name[label] = name;
    } else if (key != "vn" && key != "vt" && key != "vp" && key != "s" && key != "usemtl" && key != "mtllib" &&
               key != "l") {
      throw InputError(at + "expected an OBJ statement (v, f, g, o, ...), found '" + key + "'");
    }
  }
  if (b.surface.label_name.empty()) b.surface.label.clear();
  check_closed(path, b);
  return b.surface;
}

}  // namespace

Surface read_surface(const std::string& path) {
  if (has_extension(path, ".stl")) return read_stl(path);
  if (has_extension(path, ".off")) return read_off(path);
  if (has_extension(path, ".obj")) return read_obj(path);
  throw InputError(path + ": unknown surface format (expected .stl, .off or .obj)");
}

bool surfaces_supported() {
#ifdef CVTMESH_WITH_TETGEN
  return true;
#else
  return false;
#endif
}

Domain tetrahedralize_surface(const std::string& path, const std::string& switches) {
  for (char c : switches)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '/')
      throw InputError("TetGen switches '" + switches + "' contain '" + std::string(1, c) + "'");
  if (switches.find('p') == std::string::npos)
    throw InputError("TetGen switches '" + switches + "' must contain 'p' (tetrahedralise a surface)");
  const Surface surface = read_surface(path);
#ifdef CVTMESH_WITH_TETGEN
  return tetrahedralize(surface, switches, path);
#else
  throw InputError(path + ": surface inputs need TetGen, and this cvtmesh was built without it "
                   "(CVTMESH_WITH_TETGEN=OFF); give a tetrahedral mesh instead");
#endif
}

}  // namespace cvtmesh
