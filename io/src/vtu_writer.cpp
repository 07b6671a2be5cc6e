#include "cvtmesh/io/vtu_writer.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <memory>
#include <stdexcept>

#include "cvtmesh/io/atomic_file.hpp"

#ifdef CVTMESH_WITH_ZLIB
#include <zlib.h>
#endif

namespace cvtmesh {

namespace {

// The grid cell by cell: its per-cell arrays whole, and its point lists
// (connectivity, and for polyhedra faces) produced one cell at a time, so
// that a large mesh is never held twice: connectivity lists each cell's
// distinct points; faces, per cell, the face count then each face's size and
// points, oriented outwards from that cell.
struct Grid {
  using Values = std::function<void(int cell, std::vector<std::int64_t>& out)>;
  std::vector<std::int64_t> offsets, face_offsets;  // cumulative ends; face_offsets empty without faces
  std::vector<std::uint8_t> types;
  Values connectivity, faces;
  int cells() const { return static_cast<int>(types.size()); }
  // Calls visit(one cell's values) for each cell, in order.
  template <class Visit>
  void each(const Values& values, Visit&& visit) const {
    std::vector<std::int64_t> cell;
    for (int c = 0; c < cells(); ++c) {
      cell.clear();
      values(c, cell);
      visit(cell);
    }
  }
};

Grid polyhedra(const PolyMesh& mesh) {
  Grid g;
  auto cell_faces = std::make_shared<const std::vector<std::vector<int>>>(mesh.cell_faces());
  g.faces = [&mesh, cell_faces](int c, std::vector<std::int64_t>& out) {
    out.push_back(static_cast<std::int64_t>((*cell_faces)[c].size()));
    for (int f : (*cell_faces)[c]) {
      const int* loop = mesh.face_begin(f);
      const int n = mesh.face_size(f);
      out.push_back(n);
      for (int k = 0; k < n; ++k) out.push_back(mesh.owner[f] == c ? loop[k] : loop[n - 1 - k]);
    }
  };
  g.connectivity = [&mesh, cell_faces](int c, std::vector<std::int64_t>& out) {
    for (int f : (*cell_faces)[c]) out.insert(out.end(), mesh.face_begin(f), mesh.face_begin(f) + mesh.face_size(f));
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
  };
  g.types.assign(mesh.cell_count(), 42);  // VTK_POLYHEDRON
  std::int64_t points = 0, face_values = 0;
  std::vector<std::int64_t> cell;
  for (int c = 0; c < mesh.cell_count(); ++c) {
    cell.clear();
    g.connectivity(c, cell);
    g.offsets.push_back(points += static_cast<std::int64_t>(cell.size()));
    face_values += 1;
    for (int f : (*cell_faces)[c]) face_values += 1 + mesh.face_size(f);
    g.face_offsets.push_back(face_values);
  }
  return g;
}

// The arrays of <AppendedData>, written straight into the file as VTK reads
// them: with zlib, each array a header [#blocks, block size, size of a
// partial last block (0 if none), compressed size of each block] then the
// compressed blocks; without, the byte count then the bytes (header words
// UInt64, header_type="UInt64"). The XML before the data gives each array's
// offset, and an array's header the sizes of its compressed blocks, neither
// known before the bytes are compressed: both are written as placeholders
// and filled in once known, so that the writer holds one block of an array,
// never the file (400 MB for a million cells).
class AppendedData {
 public:
  AppendedData(std::ofstream& out, bool compress) : out_(out), compress_(compress) {}
  /// In the XML: a DataArray whose offset the next array not yet tagged gets.
  void tag(const char* type, const std::string& name, int components) {
    out_ << "<DataArray type=\"" << type << "\"";
    if (!name.empty()) out_ << " Name=\"" << name << "\"";
    if (components > 1) out_ << " NumberOfComponents=\"" << components << "\"";
    out_ << " format=\"appended\" offset=\"";
    offset_at_.push_back(out_.tellp());
    out_ << std::string(digits, '0') << "\"/>\n";
  }
  /// After the XML: where the offsets count from.
  void start() { start_ = out_.tellp(); }
  /// Starts the next array, of `bytes` bytes.
  void begin(std::size_t bytes) {
    offset_.push_back(static_cast<std::uint64_t>(out_.tellp() - start_));
    left_ = bytes;
    if (!compress_) return put(bytes);
    const std::size_t blocks = bytes == 0 ? 0 : (bytes + block - 1) / block;
    put(blocks);
    put(block);
    put(bytes % block);
    sizes_at_ = out_.tellp();
    sizes_.clear();
    for (std::size_t b = 0; b < blocks; ++b) put(0);
  }
  /// The array's next n bytes.
  void write(const void* data, std::size_t n) {
    if (n > left_) throw std::logic_error("a VTU data array got more bytes than it announced");
    left_ -= n;
    if (!compress_) return append(data, n);
    const char* in = static_cast<const char*>(data);
    while (n > 0) {
      const std::size_t take = std::min(n, block - raw_.size());
      raw_.append(in, take);
      in += take, n -= take;
      if (raw_.size() == block || left_ == 0) flush();
    }
  }
  void end() {
    if (left_ != 0 || !raw_.empty()) throw std::logic_error("a VTU data array got fewer bytes than it announced");
    if (!compress_ || sizes_.empty()) return;
    const std::streampos here = out_.tellp();
    out_.seekp(sizes_at_);
    append(sizes_.data(), 8 * sizes_.size());
    out_.seekp(here);
  }
  void add(const void* data, std::size_t bytes) {
    begin(bytes);
    write(data, bytes);
    end();
  }
  /// After the last array: the offsets into the XML.
  void finish() {
    if (offset_.size() != offset_at_.size()) throw std::logic_error("VTU data arrays and their tags do not match");
    const std::streampos here = out_.tellp();
    for (std::size_t k = 0; k < offset_.size(); ++k) {
      char text[digits + 1];
      std::snprintf(text, sizeof text, "%0*llu", digits, static_cast<unsigned long long>(offset_[k]));
      out_.seekp(offset_at_[k]);
      out_.write(text, digits);
    }
    out_.seekp(here);
  }

 private:
  static constexpr std::size_t block = 1 << 20;
  static constexpr int digits = 20;  // any 64-bit offset, zero-padded (VTK reads it as decimal)
  void flush() {
#ifdef CVTMESH_WITH_ZLIB
    uLongf size = compressBound(static_cast<uLong>(raw_.size()));
    packed_.resize(size);
    if (compress2(reinterpret_cast<Bytef*>(packed_.data()), &size, reinterpret_cast<const Bytef*>(raw_.data()),
                  static_cast<uLong>(raw_.size()), 6) != Z_OK)
      throw std::runtime_error("zlib could not compress a VTU data array");
    append(packed_.data(), size);
    sizes_.push_back(size);
#endif
    raw_.clear();
  }
  void put(std::uint64_t v) { append(&v, 8); }
  void append(const void* data, std::size_t n) { out_.write(static_cast<const char*>(data), static_cast<std::streamsize>(n)); }
  std::ofstream& out_;
  bool compress_;
  std::streampos start_{};
  std::vector<std::streampos> offset_at_;  // where each tag's offset goes in the XML
  std::vector<std::uint64_t> offset_;      // each array's offset from start_
  std::string raw_;                        // the block being filled
  std::string packed_;                     // its compressed bytes
  std::vector<std::uint64_t> sizes_;       // the current array's compressed block sizes
  std::streampos sizes_at_{};              // where they go
  std::size_t left_ = 0;                   // bytes of the array still to come
};

// The grid's points and cells; polyhedra also have faces and faceoffsets.
void write_ascii(std::ofstream& out, const std::vector<Vec3>& points, const Grid& g,
                 const std::vector<CellArray>& cell_data) {
  out.precision(17);
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
      << "<UnstructuredGrid>\n<Piece NumberOfPoints=\"" << points.size() << "\" NumberOfCells=\""
      << g.cells() << "\">\n";
  out << "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const Vec3& p : points) out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  out << "</DataArray>\n</Points>\n<Cells>\n";
  // Sixteen values a line.
  auto array = [&](const char* name, auto&& each) {
    out << "<DataArray type=\"Int64\" Name=\"" << name << "\" format=\"ascii\">\n";
    std::size_t k = 0;
    each([&](const std::vector<std::int64_t>& v) {
      for (std::int64_t x : v) out << x << ((++k) % 16 ? ' ' : '\n');
    });
    out << "\n</DataArray>\n";
  };
  auto whole = [](const std::vector<std::int64_t>& v) { return [&v](auto&& visit) { visit(v); }; };
  auto cells = [&g](const Grid::Values& values) { return [&g, &values](auto&& visit) { g.each(values, visit); }; };
  array("connectivity", cells(g.connectivity));
  array("offsets", whole(g.offsets));
  out << "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (std::size_t c = 0; c < g.types.size(); ++c) out << int(g.types[c]) << ((c + 1) % 32 ? ' ' : '\n');
  out << "\n</DataArray>\n";
  if (!g.face_offsets.empty()) {
    array("faces", cells(g.faces));
    array("faceoffsets", whole(g.face_offsets));
  }
  out << "</Cells>\n<CellData>\n";
  for (const CellArray& c : cell_data) {
    out << "<DataArray type=\"Float64\" Name=\"" << c.name << "\" format=\"ascii\">\n";
    for (std::size_t k = 0; k < c.value.size(); ++k) out << c.value[k] << ((k + 1) % 8 ? ' ' : '\n');
    out << "\n</DataArray>\n";
  }
  out << "</CellData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
}

void write_appended(std::ofstream& out, const std::vector<Vec3>& points, const Grid& g,
                    const std::vector<CellArray>& cell_data, bool compress) {
  AppendedData data(out, compress);
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\""
      << " header_type=\"UInt64\"" << (compress ? " compressor=\"vtkZLibDataCompressor\"" : "") << ">\n"
      << "<UnstructuredGrid>\n<Piece NumberOfPoints=\"" << points.size() << "\" NumberOfCells=\""
      << g.cells() << "\">\n<Points>\n";
  data.tag("Float64", "", 3);
  out << "</Points>\n<Cells>\n";
  data.tag("Int64", "connectivity", 1);
  data.tag("Int64", "offsets", 1);
  data.tag("UInt8", "types", 1);
  if (!g.face_offsets.empty()) {
    data.tag("Int64", "faces", 1);
    data.tag("Int64", "faceoffsets", 1);
  }
  out << "</Cells>\n<CellData>\n";
  for (const CellArray& c : cell_data) data.tag("Float64", c.name, 1);
  out << "</CellData>\n</Piece>\n</UnstructuredGrid>\n<AppendedData encoding=\"raw\">\n_";
  data.start();
  // The arrays in the order of their tags; the point lists produced cell by cell.
  auto int64 = [&](const std::vector<std::int64_t>& v) { data.add(v.data(), 8 * v.size()); };
  auto int64_cells = [&](const Grid::Values& values, std::int64_t count) {
    data.begin(8 * static_cast<std::size_t>(count));
    g.each(values, [&](const std::vector<std::int64_t>& v) { data.write(v.data(), 8 * v.size()); });
    data.end();
  };
  static_assert(sizeof(Vec3) == 3 * sizeof(double), "points are stored as packed triples");
  data.add(points.data(), sizeof(Vec3) * points.size());
  int64_cells(g.connectivity, g.offsets.empty() ? 0 : g.offsets.back());
  int64(g.offsets);
  data.add(g.types.data(), g.types.size());
  if (!g.face_offsets.empty()) {
    int64_cells(g.faces, g.face_offsets.back());
    int64(g.face_offsets);
  }
  for (const CellArray& c : cell_data) data.add(c.value.data(), 8 * c.value.size());
  out << "\n</AppendedData>\n</VTKFile>\n";
  data.finish();
}

void write_grid(const std::string& path, const std::vector<Vec3>& points, const Grid& grid,
                const std::vector<CellArray>& cell_data, VtuEncoding encoding) {
  for (const CellArray& a : cell_data)
    if (a.value.size() != grid.types.size())
      throw std::invalid_argument("cell array '" + a.name + "' does not have one value per cell");
  AtomicFile file(path);
  if (encoding == VtuEncoding::Ascii) write_ascii(file.stream(), points, grid, cell_data);
  else write_appended(file.stream(), points, grid, cell_data, vtu_compression_available());
  file.commit();
}

}  // namespace

void write_vtu(const std::string& path, const PolyMesh& mesh, const std::vector<CellArray>& cell_data,
               VtuEncoding encoding) {
  write_grid(path, mesh.points, polyhedra(mesh), cell_data, encoding);
}

void write_tetrahedra_vtu(const std::string& path, const std::vector<Vec3>& points,
                          const std::vector<std::array<int, 4>>& tetrahedra, const std::vector<CellArray>& cell_data,
                          VtuEncoding encoding) {
  Grid g;
  g.connectivity = [&tetrahedra](int c, std::vector<std::int64_t>& out) {
    out.insert(out.end(), tetrahedra[c].begin(), tetrahedra[c].end());
  };
  for (std::size_t t = 0; t < tetrahedra.size(); ++t) g.offsets.push_back(4 * static_cast<std::int64_t>(t + 1));
  g.types.assign(tetrahedra.size(), 10);  // VTK_TETRA
  write_grid(path, points, g, cell_data, encoding);
}

bool vtu_compression_available() {
#ifdef CVTMESH_WITH_ZLIB
  return true;
#else
  return false;
#endif
}

}  // namespace cvtmesh
