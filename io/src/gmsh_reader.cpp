// Gmsh .msh reader, ASCII versions 2.2 and 4.1: tetrahedra (element type 4)
// and their physical tags (as region ids), triangles (type 2) and theirs (as
// surface labels, named by $PhysicalNames); other elements are skipped.
#include <cmath>
#include <limits>
#include <map>

#include "cvtmesh/engine/error.hpp"
#include "cvtmesh/io/domain_io.hpp"
#include "text_tokens.hpp"

namespace cvtmesh {

namespace {

// Skips a section this reader does not use, up to its $End marker.
void skip_section(Tokens& in, const std::string& name) {
  const std::string end = "$End" + name.substr(1);
  if (!in.skip_past(end)) in.fail(end);
}

}  // namespace

Domain read_gmsh(const std::string& path) {
  Tokens in(path, false, 0, true);
  double version = 0;
  std::map<long, int> node_index;  // Gmsh node tag -> our index
  std::vector<Vec3> pts;
  std::vector<std::array<long, 4>> tet_tags;
  std::vector<int> region;
  std::map<int, int> volume_physical, surface_physical;  // 4.1: entity -> first physical tag
  std::vector<SurfaceLabel> labels;
  std::vector<std::array<long, 3>> tri_tags;
  std::map<int, std::string> names;
  // Tags become ints: they must be integers of int's range (an entity's line is read as doubles).
  auto tag = [&](auto x, const char* what) {
    const double d = static_cast<double>(x);
    if (!(std::abs(d) <= std::numeric_limits<int>::max()) || d != std::floor(d)) in.fail_last(what);
    return static_cast<int>(x);
  };
  while (!in.done()) {
    const std::string line = in.word("a section");
    if (line == "$MeshFormat") {
      const auto v = in.line_numbers<double>("the format line", "'version file-type data-size'", 3);
      version = v[0];
      if (v[1] != 0) in.fail_last("an ASCII mesh (file-type 0); binary .msh files are not supported");
      if (version != 2.2 && std::floor(version) != 4) in.fail_last("format version 2.2 or 4.1");
      in.expect("$EndMeshFormat");
    } else if (line == "$Entities" && version >= 4) {
      const auto n = in.line_numbers<long>("entity counts", "four entity counts", 4);
      for (long k = 0; k < n[0] + n[1]; ++k)
        if (in.line_words().empty()) in.fail("an entity");
      for (int dim = 2; dim <= 3; ++dim)
        for (long k = 0; k < n[dim]; ++k) {
          const auto v = in.line_numbers<double>("an entity", dim == 2 ? "a surface entity" : "a volume entity", 8);
          const int nphys = tag(v[7], "a number of physical tags");
          if (nphys > 0 && static_cast<long>(v.size()) > 8)
            (dim == 2 ? surface_physical : volume_physical)[tag(v[0], "an entity tag")] = tag(v[8], "a physical tag");
        }
      in.expect("$EndEntities");
    } else if (line == "$Nodes") {
      if (version == 0) in.fail_last("$MeshFormat before $Nodes");
      if (version < 4) {
        const long n = in.line_numbers<long>("the number of nodes", "the number of nodes")[0];
        for (long k = 0; k < n; ++k) {
          const auto v = in.line_numbers<double>("a node line", "'tag x y z'", 4);
          node_index[std::lround(v[0])] = static_cast<int>(pts.size());
          pts.emplace_back(v[1], v[2], v[3]);
        }
      } else {
        const auto h = in.line_numbers<long>("the nodes header", "'blocks nodes min max'", 4);
        for (long b = 0; b < h[0]; ++b) {
          const auto bh = in.line_numbers<long>("a node block header", "'dim tag parametric count'", 4);
          std::vector<long> tags;
          for (long k = 0; k < bh[3]; ++k) tags.push_back(in.line_numbers<long>("a node tag", "a node tag")[0]);
          for (long k = 0; k < bh[3]; ++k) {
            const auto v = in.line_numbers<double>("node coordinates", "'x y z'", 3);
            node_index[tags[k]] = static_cast<int>(pts.size());
            pts.emplace_back(v[0], v[1], v[2]);
          }
        }
      }
      in.expect("$EndNodes");
    } else if (line == "$Elements") {
      if (version < 4) {
        const long n = in.line_numbers<long>("the number of elements", "the number of elements")[0];
        for (long k = 0; k < n; ++k) {
          const auto v = in.line_numbers<long>("an element line", "'tag type ntags tags... nodes...'", 3);
          const long ntags = v[2];
          if (ntags < 0) in.fail_last("a non-negative number of tags");
          if (v[1] == 2) {
            if (static_cast<long>(v.size()) != 3 + ntags + 3) in.fail_last("a triangle with 3 nodes");
            tri_tags.push_back({v[3 + ntags], v[4 + ntags], v[5 + ntags]});
            labels.push_back({{0, 0, 0}, ntags > 0 ? tag(v[3], "a physical tag") : 0});
          }
          if (v[1] != 4) continue;
          if (static_cast<long>(v.size()) != 3 + ntags + 4) in.fail_last("a tetrahedron with 4 nodes");
          tet_tags.push_back({v[3 + ntags], v[4 + ntags], v[5 + ntags], v[6 + ntags]});
          region.push_back(ntags > 0 ? tag(v[3], "a physical tag") : 0);
        }
      } else {
        const auto h = in.line_numbers<long>("the elements header", "'blocks elements min max'", 4);
        for (long b = 0; b < h[0]; ++b) {
          const auto bh = in.line_numbers<long>("an element block header", "'dim tag type count'", 4);
          const int entity = tag(bh[1], "an entity tag");
          for (long k = 0; k < bh[3]; ++k) {
            const auto v = in.line_numbers<long>("an element", "'tag nodes...'", 2);
            if (bh[0] == 2 && bh[2] == 2) {
              if (v.size() != 4) in.fail_last("a triangle with 3 nodes");
              tri_tags.push_back({v[1], v[2], v[3]});
              const auto phys = surface_physical.find(entity);
              labels.push_back({{0, 0, 0}, phys != surface_physical.end() ? phys->second : entity});
            }
            if (bh[2] != 4) continue;
            if (v.size() != 5) in.fail_last("a tetrahedron with 4 nodes");
            tet_tags.push_back({v[1], v[2], v[3], v[4]});
            const auto phys = volume_physical.find(entity);
            region.push_back(phys != volume_physical.end() ? phys->second : entity);
          }
        }
      }
      in.expect("$EndElements");
    } else if (line == "$PhysicalNames") {
      const long n = in.line_numbers<long>("the number of physical names", "the number of physical names")[0];
      for (long k = 0; k < n; ++k) {
        const char* format = "'dim tag \"name\"'";
        if (in.done()) in.fail(format);
        const std::vector<std::string> w = in.line_words();
        long dim = 0, physical = 0;
        if (w.size() != 3 || !parse_number(w[0], dim) || !parse_number(w[1], physical) || w[2].size() < 2 ||
            w[2].front() != '"' || w[2].back() != '"')
          in.fail_last(format);
        if (dim == 2) names[tag(physical, "a physical tag")] = w[2].substr(1, w[2].size() - 2);
      }
      in.expect("$EndPhysicalNames");
    } else if (line[0] == '$') {
      skip_section(in, line);
    } else {
      in.fail_last("a section such as $MeshFormat, $Nodes or $Elements");
    }
  }
  if (version == 0) throw InputError(path + ": no $MeshFormat section");
  if (tet_tags.empty()) throw InputError(path + ": no tetrahedra (element type 4)");
  auto node = [&](long tag, const char* element, std::size_t number) {
    const auto it = node_index.find(tag);
    if (it == node_index.end())
      throw InputError(path + ": " + element + " " + std::to_string(number + 1) + " refers to unknown node " +
                       std::to_string(tag));
    return it->second;
  };
  std::vector<std::array<int, 4>> tets(tet_tags.size());
  for (std::size_t t = 0; t < tet_tags.size(); ++t)
    for (int k = 0; k < 4; ++k) tets[t][k] = node(tet_tags[t][k], "tetrahedron", t);
  for (std::size_t t = 0; t < tri_tags.size(); ++t)
    for (int k = 0; k < 3; ++k) labels[t].triangle[k] = node(tri_tags[t][k], "triangle", t);
  // Gmsh orders tetrahedra either way round; orient them positively.
  for (auto& t : tets)
    if (tet_volume(pts[t[0]], pts[t[1]], pts[t[2]], pts[t[3]]) < 0) std::swap(t[2], t[3]);
  Domain d(path, std::move(pts), std::move(tets), std::move(region), labels);
  d.name_labels(std::move(names));
  return d;
}

}  // namespace cvtmesh
