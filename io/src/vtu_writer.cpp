#include "cvtmesh/io/vtu_writer.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <stdexcept>

#include "cvtmesh/io/atomic_file.hpp"

#ifdef CVTMESH_WITH_ZLIB
#include <zlib.h>
#endif

namespace cvtmesh {

namespace {

// The arrays of the grid, in the order of the file.
struct Arrays {
  std::vector<std::int64_t> connectivity, offsets, faces, face_offsets;
  std::vector<std::uint8_t> types;
};

// connectivity: each cell's distinct points; faces: per cell, the face count
// then each face's size and points, oriented outwards from that cell.
Arrays arrays_of(const PolyMesh& mesh) {
  Arrays a;
  const auto cell_faces = mesh.cell_faces();
  std::vector<int> pts;
  for (int c = 0; c < mesh.cell_count(); ++c) {
    pts.clear();
    a.faces.push_back(static_cast<std::int64_t>(cell_faces[c].size()));
    for (int f : cell_faces[c]) {
      const int* loop = mesh.face_begin(f);
      const int n = mesh.face_size(f);
      a.faces.push_back(n);
      for (int k = 0; k < n; ++k) {
        const int v = mesh.owner[f] == c ? loop[k] : loop[n - 1 - k];
        a.faces.push_back(v);
        pts.push_back(v);
      }
    }
    std::sort(pts.begin(), pts.end());
    pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
    a.connectivity.insert(a.connectivity.end(), pts.begin(), pts.end());
    a.offsets.push_back(static_cast<std::int64_t>(a.connectivity.size()));
    a.face_offsets.push_back(static_cast<std::int64_t>(a.faces.size()));
  }
  a.types.assign(mesh.cell_count(), 42);  // VTK_POLYHEDRON
  return a;
}

// The bytes of one array as VTK reads them from appended raw data: with zlib,
// a header [#blocks, block size, size of a partial last block (0 if none),
// compressed size of each block] then the compressed blocks; without, the byte
// count then the bytes. Header words are UInt64 (header_type="UInt64").
class AppendedData {
 public:
  explicit AppendedData(bool compress) : compress_(compress) {}
  /// Appends `bytes` bytes at `data`; returns the array's offset.
  std::size_t add(const void* data, std::size_t bytes) {
    const std::size_t offset = blob_.size();
    if (!compress_) {
      put(static_cast<std::uint64_t>(bytes));
      append(data, bytes);
      return offset;
    }
#ifdef CVTMESH_WITH_ZLIB
    const std::size_t block = 1 << 20;
    const std::size_t blocks = bytes == 0 ? 0 : (bytes + block - 1) / block;
    put(static_cast<std::uint64_t>(blocks));
    put(static_cast<std::uint64_t>(block));
    put(static_cast<std::uint64_t>(bytes % block));
    const std::size_t sizes = blob_.size();
    for (std::size_t b = 0; b < blocks; ++b) put(std::uint64_t{0});
    const auto* in = static_cast<const Bytef*>(data);
    for (std::size_t b = 0; b < blocks; ++b) {
      const std::size_t n = std::min(block, bytes - b * block);
      uLongf out = compressBound(static_cast<uLong>(n));
      const std::size_t at = blob_.size();
      blob_.resize(at + out);
      if (compress2(reinterpret_cast<Bytef*>(&blob_[at]), &out, in + b * block, static_cast<uLong>(n), 6) != Z_OK)
        throw std::runtime_error("zlib could not compress a VTU data array");
      blob_.resize(at + out);
      const std::uint64_t size = out;
      std::memcpy(&blob_[sizes + 8 * b], &size, 8);
    }
#endif
    return offset;
  }
  const std::string& bytes() const { return blob_; }

 private:
  void put(std::uint64_t v) { append(&v, 8); }
  void append(const void* data, std::size_t n) { blob_.append(static_cast<const char*>(data), n); }
  bool compress_;
  std::string blob_;
};

// The grid's points and cells; polyhedra also have faces and faceoffsets.
void write_ascii(std::ofstream& out, const std::vector<Vec3>& points, const Arrays& a,
                 const std::vector<CellArray>& cell_data) {
  out.precision(17);
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
      << "<UnstructuredGrid>\n<Piece NumberOfPoints=\"" << points.size() << "\" NumberOfCells=\""
      << a.types.size() << "\">\n";
  out << "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const Vec3& p : points) out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  out << "</DataArray>\n</Points>\n<Cells>\n";
  auto array = [&](const char* name, const std::vector<std::int64_t>& v) {
    out << "<DataArray type=\"Int64\" Name=\"" << name << "\" format=\"ascii\">\n";
    for (std::size_t k = 0; k < v.size(); ++k) out << v[k] << ((k + 1) % 16 ? ' ' : '\n');
    out << "\n</DataArray>\n";
  };
  array("connectivity", a.connectivity);
  array("offsets", a.offsets);
  out << "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (std::size_t c = 0; c < a.types.size(); ++c) out << int(a.types[c]) << ((c + 1) % 32 ? ' ' : '\n');
  out << "\n</DataArray>\n";
  if (!a.face_offsets.empty()) {
    array("faces", a.faces);
    array("faceoffsets", a.face_offsets);
  }
  out << "</Cells>\n<CellData>\n";
  for (const CellArray& c : cell_data) {
    out << "<DataArray type=\"Float64\" Name=\"" << c.name << "\" format=\"ascii\">\n";
    for (std::size_t k = 0; k < c.value.size(); ++k) out << c.value[k] << ((k + 1) % 8 ? ' ' : '\n');
    out << "\n</DataArray>\n";
  }
  out << "</CellData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
}

void write_appended(std::ofstream& out, const std::vector<Vec3>& points, const Arrays& a,
                    const std::vector<CellArray>& cell_data, bool compress) {
  AppendedData data(compress);
  auto array = [&](const char* type, const std::string& name, int components, const void* values, std::size_t bytes) {
    out << "<DataArray type=\"" << type << "\"";
    if (!name.empty()) out << " Name=\"" << name << "\"";
    if (components > 1) out << " NumberOfComponents=\"" << components << "\"";
    out << " format=\"appended\" offset=\"" << data.add(values, bytes) << "\"/>\n";
  };
  auto int64 = [&](const char* name, const std::vector<std::int64_t>& v) {
    array("Int64", name, 1, v.data(), 8 * v.size());
  };
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\""
      << " header_type=\"UInt64\"" << (compress ? " compressor=\"vtkZLibDataCompressor\"" : "") << ">\n"
      << "<UnstructuredGrid>\n<Piece NumberOfPoints=\"" << points.size() << "\" NumberOfCells=\""
      << a.types.size() << "\">\n<Points>\n";
  static_assert(sizeof(Vec3) == 3 * sizeof(double), "points are stored as packed triples");
  array("Float64", "", 3, points.data(), sizeof(Vec3) * points.size());
  out << "</Points>\n<Cells>\n";
  int64("connectivity", a.connectivity);
  int64("offsets", a.offsets);
  array("UInt8", "types", 1, a.types.data(), a.types.size());
  if (!a.face_offsets.empty()) {
    int64("faces", a.faces);
    int64("faceoffsets", a.face_offsets);
  }
  out << "</Cells>\n<CellData>\n";
  for (const CellArray& c : cell_data) array("Float64", c.name, 1, c.value.data(), 8 * c.value.size());
  out << "</CellData>\n</Piece>\n</UnstructuredGrid>\n<AppendedData encoding=\"raw\">\n_";
  out.write(data.bytes().data(), static_cast<std::streamsize>(data.bytes().size()));
  out << "\n</AppendedData>\n</VTKFile>\n";
}

void write_grid(const std::string& path, const std::vector<Vec3>& points, const Arrays& arrays,
                const std::vector<CellArray>& cell_data, VtuEncoding encoding) {
  for (const CellArray& a : cell_data)
    if (a.value.size() != arrays.types.size())
      throw std::invalid_argument("cell array '" + a.name + "' does not have one value per cell");
  AtomicFile file(path);
  if (encoding == VtuEncoding::Ascii) write_ascii(file.stream(), points, arrays, cell_data);
  else write_appended(file.stream(), points, arrays, cell_data, vtu_compression_available());
  file.commit();
}

}  // namespace

void write_vtu(const std::string& path, const PolyMesh& mesh, const std::vector<CellArray>& cell_data,
               VtuEncoding encoding) {
  write_grid(path, mesh.points, arrays_of(mesh), cell_data, encoding);
}

void write_tetrahedra_vtu(const std::string& path, const std::vector<Vec3>& points,
                          const std::vector<std::array<int, 4>>& tetrahedra, const std::vector<CellArray>& cell_data,
                          VtuEncoding encoding) {
  Arrays a;
  for (const auto& t : tetrahedra) {
    for (int v : t) a.connectivity.push_back(v);
    a.offsets.push_back(static_cast<std::int64_t>(a.connectivity.size()));
  }
  a.types.assign(tetrahedra.size(), 10);  // VTK_TETRA
  write_grid(path, points, a, cell_data, encoding);
}

bool vtu_compression_available() {
#ifdef CVTMESH_WITH_ZLIB
  return true;
#else
  return false;
#endif
}

}  // namespace cvtmesh
