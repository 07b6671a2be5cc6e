#include "cvtmesh/io/polymesh_io.hpp"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>

#include "cvtmesh/engine/error.hpp"
#include "cvtmesh/io/vtk_io.hpp"

namespace cvtmesh {

namespace fs = std::filesystem;

namespace {

// Faces of cells, matched by point set: the first cell to list a face owns it.
class FaceMatcher {
 public:
  explicit FaceMatcher(PolyMesh& mesh, std::vector<std::string>& problems) : mesh_(mesh), problems_(problems) {}
  void add(int cell, const std::vector<int>& loop) {
    std::vector<int> key = loop;
    std::sort(key.begin(), key.end());
    const auto [it, fresh] = index_.emplace(key, mesh_.face_count());
    if (fresh) {
      mesh_.face_points.insert(mesh_.face_points.end(), loop.begin(), loop.end());
      mesh_.face_offset.push_back(static_cast<int>(mesh_.face_points.size()));
      mesh_.owner.push_back(cell);
      mesh_.neighbour.push_back(-1);
      return;
    }
    const int f = it->second;
    if (mesh_.neighbour[f] >= 0) {
      note("a face of cell " + std::to_string(cell) + " is shared by more than two cells");
      return;
    }
    // The neighbour must run the loop the other way round.
    std::vector<int> own(mesh_.face_begin(f), mesh_.face_begin(f) + mesh_.face_size(f)), back = loop;
    std::reverse(back.begin(), back.end());
    std::rotate(back.begin(), std::find(back.begin(), back.end(), own[0]), back.end());
    if (back != own)
      note("cells " + std::to_string(mesh_.owner[f]) + " and " + std::to_string(cell) +
           " share a face in the same orientation");
    mesh_.neighbour[f] = cell;
  }

 private:
  void note(const std::string& s) {
    if (problems_.size() < 10) problems_.push_back(s);
  }
  PolyMesh& mesh_;
  std::vector<std::string>& problems_;
  std::map<std::vector<int>, int> index_;
};

PolyMesh from_vtu(const std::string& path, std::vector<std::string>& problems) {
  const VtkGrid g = read_vtk_grid(path);
  PolyMesh mesh;
  mesh.points = g.points;
  FaceMatcher faces(mesh, problems);
  // VTK_TETRA's faces, outward for a positively oriented tetrahedron.
  const int tet_faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  const long np = static_cast<long>(g.points.size());
  long stream = 0;
  for (std::size_t c = 0; c < g.types.size(); ++c) {
    const int cell = static_cast<int>(c);
    const long begin = c ? g.offsets[c - 1] : 0;
    if (g.types[c] == 10 && g.offsets[c] - begin == 4) {
      std::array<int, 4> v;
      for (int k = 0; k < 4; ++k) v[k] = static_cast<int>(g.connectivity[begin + k]);
      if (tet_volume(g.points[v[0]], g.points[v[1]], g.points[v[2]], g.points[v[3]]) < 0) std::swap(v[1], v[2]);
      for (const auto& f : tet_faces) faces.add(cell, {v[f[0]], v[f[1]], v[f[2]]});
    } else if (g.types[c] == 42) {
      if (g.face_offsets.size() != g.types.size() || g.face_offsets[c] < 0)
        throw InputError(path + ": polyhedron " + std::to_string(c) + " has no faces/faceoffsets entry");
      // faceoffsets holds the end of each polyhedron's part of the stream.
      const long end = g.face_offsets[c];
      long k = stream;
      auto take = [&]() {
        if (k >= end || k >= static_cast<long>(g.faces.size()))
          throw InputError(path + ": the face stream of polyhedron " + std::to_string(c) + " is truncated");
        return g.faces[k++];
      };
      const long nf = take();
      if (nf < 4) throw InputError(path + ": polyhedron " + std::to_string(c) + " has fewer than 4 faces");
      for (long f = 0; f < nf; ++f) {
        const long n = take();
        if (n < 3 || n > 100000) throw InputError(path + ": a face of polyhedron " + std::to_string(c) + " has " + std::to_string(n) + " points");
        std::vector<int> loop;
        for (long j = 0; j < n; ++j) {
          const long v = take();
          if (v < 0 || v >= np) throw InputError(path + ": polyhedron " + std::to_string(c) + " refers to point " + std::to_string(v));
          loop.push_back(static_cast<int>(v));
        }
        faces.add(cell, loop);
      }
      if (k != end) throw InputError(path + ": the face stream of polyhedron " + std::to_string(c) + " has extra values");
      stream = end;
    } else {
      throw InputError(path + ": cell " + std::to_string(c) + " has VTK type " + std::to_string(g.types[c]) +
                       " (expected polyhedra, type 42, or tetrahedra, type 10)");
    }
    mesh.cell_seed.push_back(cell);
  }
  const std::vector<double> region = g.cell_array({"region"});
  mesh.cell_region.assign(mesh.cell_count(), 0);
  for (std::size_t c = 0; c < region.size() && c < mesh.cell_region.size(); ++c) mesh.cell_region[c] = static_cast<int>(region[c]);
  mesh.face_plane.assign(mesh.face_count(), -1);
  mesh.face_label.assign(mesh.face_count(), -1);
  for (int f = 0; f < mesh.face_count(); ++f)
    if (mesh.neighbour[f] < 0) mesh.face_label[f] = 0;
  return mesh;
}

// One OpenFOAM polyMesh file: the FoamFile header, then a list. Not on the
// shared tokenizer (text_tokens.hpp): a binary polyMesh list is raw bytes
// between parentheses, and ASCII lists need no space around them ("3(0 1 2)"),
// so this reads the file as a character stream.
class FoamFile {
 public:
  explicit FoamFile(const fs::path& path) : path_(path.string()) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path_ + ": cannot open file");
    text_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    const std::size_t head = text_.find("FoamFile");
    if (head == std::string::npos) fail(0, "a FoamFile header");
    const std::size_t close = text_.find('}', head);
    if (close == std::string::npos) fail(head, "the end of the FoamFile header");
    const std::string header = text_.substr(head, close - head);
    binary_ = header.find("binary") != std::string::npos;
    if (binary_ && header.find("label=32") == std::string::npos && header.find("arch") != std::string::npos)
      fail(head, "32-bit labels in a binary file");
    pos_ = close + 1;
  }
  bool binary() const { return binary_; }

  /// The next character after whitespace and comments, not consumed (0 at the end).
  char peek() {
    skip();
    return pos_ < text_.size() ? text_[pos_] : '\0';
  }
  /// A name or keyword: letters, digits and _ < > . : -
  std::string word() {
    skip();
    const std::size_t start = pos_;
    while (pos_ < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[pos_])) ||
                                   std::strchr("_<>.:-", text_[pos_]) != nullptr))
      ++pos_;
    if (pos_ == start) fail(pos_, "a name");
    return text_.substr(start, pos_ - start);
  }
  /// Past the ';' that ends a dictionary entry of no interest.
  void skip_entry() {
    const std::size_t end = text_.find(';', pos_);
    if (end == std::string::npos) fail(pos_, "';'");
    pos_ = end + 1;
  }

  long count() {
    skip();
    char* end = nullptr;
    const long n = std::strtol(text_.c_str() + pos_, &end, 10);
    if (end == text_.c_str() + pos_ || n < 0 || n > 2000000000) fail(pos_, "a list size");
    pos_ = static_cast<std::size_t>(end - text_.c_str());
    return n;
  }
  void expect(char c) {
    skip();
    if (pos_ >= text_.size() || text_[pos_] != c) fail(pos_, std::string("'") + c + "'");
    ++pos_;
  }
  double real() {
    skip();
    char* end = nullptr;
    const double v = std::strtod(text_.c_str() + pos_, &end);
    if (end == text_.c_str() + pos_ || !std::isfinite(v)) fail(pos_, "a number");
    pos_ = static_cast<std::size_t>(end - text_.c_str());
    return v;
  }
  long label() {
    const double v = real();
    if (v != std::floor(v) || std::abs(v) > std::numeric_limits<int>::max()) fail(pos_, "an integer label");
    return static_cast<long>(v);
  }
  template <class T>
  std::vector<T> raw(long n) {  // binary: "n(" then n values then ")"
    expect('(');
    const std::size_t bytes = static_cast<std::size_t>(n) * sizeof(T);
    if (pos_ + bytes > text_.size()) fail(pos_, std::to_string(n) + " binary values but the file ended");
    std::vector<T> v(n);
    if (bytes > 0) std::memcpy(v.data(), text_.data() + pos_, bytes);
    pos_ += bytes;
    expect(')');
    return v;
  }
  std::vector<long> labels() {
    const long n = count();
    std::vector<long> v;
    if (binary_) {
      for (std::int32_t x : raw<std::int32_t>(n)) v.push_back(x);
      return v;
    }
    expect('(');
    for (long i = 0; i < n; ++i) v.push_back(label());
    expect(')');
    return v;
  }
  [[noreturn]] void fail(std::size_t at, const std::string& what) const {
    const long line = 1 + std::count(text_.begin(), text_.begin() + static_cast<long>(std::min(at, text_.size())), '\n');
    throw InputError(path_ + ":" + std::to_string(line) + ": expected " + what);
  }

 private:
  void skip() {  // whitespace and // comments
    for (;;) {
      while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
      if (text_.compare(pos_, 2, "//") == 0) {
        pos_ = text_.find('\n', pos_);
        if (pos_ == std::string::npos) pos_ = text_.size();
        continue;
      }
      return;
    }
  }
  std::string path_, text_;
  std::size_t pos_ = 0;
  bool binary_ = false;
};

// The region of each cell from the cellZones file, as write_openfoam names
// them (region<id>; any other zone is numbered by its place, from 1), so that
// faces between zones are checked as interfaces, as in the VTU's region data.
// Cells in no zone, or a case without cellZones, are region 0.
std::vector<int> cell_zones(const fs::path& poly, long cells) {
  std::vector<int> region(static_cast<std::size_t>(cells), 0);
  const fs::path path = poly / "cellZones";
  if (!fs::exists(path)) return region;
  FoamFile f(path);
  const long zones = f.count();
  f.expect('(');
  for (long z = 0; z < zones; ++z) {
    const std::string name = f.word();
    int id = static_cast<int>(z + 1);
    if (name.size() > 6 && name.compare(0, 6, "region") == 0 &&
        name.find_first_not_of("0123456789", 6) == std::string::npos && name.size() < 15)
      id = std::stoi(name.substr(6));
    f.expect('{');
    while (f.peek() != '}') {
      if (f.word() != "cellLabels") {
        f.skip_entry();
        continue;
      }
      if (f.word() != "List<label>")
        throw InputError(path.string() + ": zone " + name + ": expected cellLabels List<label>");
      for (long c : f.labels()) {
        if (c < 0 || c >= cells) throw InputError(path.string() + ": zone " + name + " has cell " + std::to_string(c) +
                                                  " of " + std::to_string(cells));
        region[static_cast<std::size_t>(c)] = id;
      }
      f.expect(';');
    }
    f.expect('}');
  }
  f.expect(')');
  return region;
}

PolyMesh from_openfoam(const fs::path& dir, std::vector<std::string>& problems) {
  fs::path poly = dir;
  if (fs::is_directory(dir / "constant" / "polyMesh")) poly = dir / "constant" / "polyMesh";
  PolyMesh mesh;
  {
    FoamFile f(poly / "points");
    const long n = f.count();
    if (f.binary()) {
      const auto v = f.raw<double>(3 * n);
      for (long i = 0; i < n; ++i) mesh.points.emplace_back(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
    } else {
      f.expect('(');
      for (long i = 0; i < n; ++i) {
        f.expect('(');
        Vec3 p;
        for (int k = 0; k < 3; ++k) p[k] = f.real();
        f.expect(')');
        mesh.points.push_back(p);
      }
      f.expect(')');
    }
  }
  const long np = static_cast<long>(mesh.points.size());
  auto point = [&](long v, const char* file) {
    if (v < 0 || v >= np) throw InputError((poly / file).string() + ": point " + std::to_string(v) + " is out of range");
    return static_cast<int>(v);
  };
  {
    FoamFile f(poly / "faces");
    if (f.binary()) {  // faceCompactList
      const std::vector<long> offsets = f.labels(), pts = f.labels();
      for (std::size_t i = 0; i + 1 < offsets.size(); ++i) {
        if (offsets[i] < 0 || offsets[i] > offsets[i + 1] || offsets[i + 1] > static_cast<long>(pts.size()))
          throw InputError((poly / "faces").string() + ": face offsets out of order");
        for (long k = offsets[i]; k < offsets[i + 1]; ++k) mesh.face_points.push_back(point(pts[k], "faces"));
        mesh.face_offset.push_back(static_cast<int>(mesh.face_points.size()));
      }
    } else {
      const long n = f.count();
      f.expect('(');
      for (long i = 0; i < n; ++i) {
        const long k = f.count();
        f.expect('(');
        for (long j = 0; j < k; ++j) mesh.face_points.push_back(point(f.label(), "faces"));
        f.expect(')');
        mesh.face_offset.push_back(static_cast<int>(mesh.face_points.size()));
      }
      f.expect(')');
    }
  }
  const std::vector<long> owner = FoamFile(poly / "owner").labels();
  const std::vector<long> neighbour = FoamFile(poly / "neighbour").labels();
  const long nf = static_cast<long>(mesh.face_offset.size()) - 1;
  if (static_cast<long>(owner.size()) != nf)
    throw InputError((poly / "owner").string() + ": " + std::to_string(owner.size()) + " owners for " + std::to_string(nf) + " faces");
  if (static_cast<long>(neighbour.size()) > nf) throw InputError((poly / "neighbour").string() + ": more neighbours than faces");
  long cells = 0;
  for (long c : owner) cells = std::max(cells, c + 1);
  for (long c : neighbour) cells = std::max(cells, c + 1);
  for (long f = 0; f < nf; ++f) {
    const long o = owner[f], n = f < static_cast<long>(neighbour.size()) ? neighbour[f] : -1;
    if (o < 0 || (f < static_cast<long>(neighbour.size()) && n < 0))
      throw InputError((poly / "owner").string() + ": face " + std::to_string(f) + " has a negative cell");
    if (n >= 0 && n <= o && problems.size() < 10)
      problems.push_back("face " + std::to_string(f) + ": owner " + std::to_string(o) + " is not below neighbour " + std::to_string(n));
    mesh.owner.push_back(static_cast<int>(o));
    mesh.neighbour.push_back(static_cast<int>(n));
    mesh.face_plane.push_back(-1);
    mesh.face_label.push_back(n < 0 ? 0 : -1);
  }
  // polyMesh numbers its cells 0..n-1, each bounded by faces.
  std::vector<int> uses(static_cast<std::size_t>(std::min(cells, 2 * nf + 1)), 0);
  for (long f = 0; f < nf; ++f)
    for (long c : {mesh.owner[f], mesh.neighbour[f]})
      if (c >= 0 && c < static_cast<long>(uses.size())) ++uses[c];
  for (long c = 0; c < cells; ++c)
    if (c >= static_cast<long>(uses.size()) || uses[c] == 0)
      throw InputError((poly / "owner").string() + ": cell " + std::to_string(c) + " has no faces");
  for (long c = 0; c < cells; ++c) mesh.cell_seed.push_back(static_cast<int>(c));
  mesh.cell_region = cell_zones(poly, cells);
  return mesh;
}

}  // namespace

PolyMesh read_polymesh(const std::string& path, std::vector<std::string>& problems) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) return from_openfoam(path, problems);
  if (!fs::exists(path, ec)) throw InputError(path + ": no such file or directory");
  return from_vtu(path, problems);
}

}  // namespace cvtmesh
