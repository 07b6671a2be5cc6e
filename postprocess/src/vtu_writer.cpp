#include "cvtmesh/postprocess/vtu_writer.hpp"

#include <algorithm>
#include <stdexcept>

#include "cvtmesh/engine/atomic_file.hpp"

namespace cvtmesh {

void write_vtu(const std::string& path, const PolyMesh& mesh, const std::vector<CellArray>& cell_data) {
  for (const CellArray& a : cell_data)
    if (static_cast<int>(a.value.size()) != mesh.cell_count())
      throw std::invalid_argument("cell array '" + a.name + "' does not have one value per cell");
  AtomicFile file(path);
  std::ofstream& out = file.stream();
  out.precision(17);
  const auto faces = mesh.cell_faces();
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
      << "<UnstructuredGrid>\n<Piece NumberOfPoints=\"" << mesh.points.size() << "\" NumberOfCells=\""
      << mesh.cell_count() << "\">\n";
  out << "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const Vec3& p : mesh.points) out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  out << "</DataArray>\n</Points>\n<Cells>\n";

  // connectivity: each cell's distinct points; faces: per cell, the face count
  // then each face's size and points, oriented outwards from that cell.
  std::vector<long> connectivity, offsets, face_stream, face_offsets;
  for (int c = 0; c < mesh.cell_count(); ++c) {
    std::vector<int> pts;
    face_stream.push_back(static_cast<long>(faces[c].size()));
    for (int f : faces[c]) {
      std::vector<int> loop(mesh.face_begin(f), mesh.face_begin(f) + mesh.face_size(f));
      if (mesh.owner[f] != c) std::reverse(loop.begin(), loop.end());
      face_stream.push_back(static_cast<long>(loop.size()));
      for (int v : loop) {
        face_stream.push_back(v);
        pts.push_back(v);
      }
    }
    std::sort(pts.begin(), pts.end());
    pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
    connectivity.insert(connectivity.end(), pts.begin(), pts.end());
    offsets.push_back(static_cast<long>(connectivity.size()));
    face_offsets.push_back(static_cast<long>(face_stream.size()));
  }
  auto array = [&](const char* name, const std::vector<long>& v) {
    out << "<DataArray type=\"Int64\" Name=\"" << name << "\" format=\"ascii\">\n";
    for (std::size_t k = 0; k < v.size(); ++k) out << v[k] << ((k + 1) % 16 ? ' ' : '\n');
    out << "\n</DataArray>\n";
  };
  array("connectivity", connectivity);
  array("offsets", offsets);
  out << "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (int c = 0; c < mesh.cell_count(); ++c) out << "42" << ((c + 1) % 32 ? ' ' : '\n');
  out << "\n</DataArray>\n";
  array("faces", face_stream);
  array("faceoffsets", face_offsets);
  out << "</Cells>\n<CellData>\n";
  for (const CellArray& a : cell_data) {
    out << "<DataArray type=\"Float64\" Name=\"" << a.name << "\" format=\"ascii\">\n";
    for (std::size_t k = 0; k < a.value.size(); ++k) out << a.value[k] << ((k + 1) % 8 ? ' ' : '\n');
    out << "\n</DataArray>\n";
  }
  out << "</CellData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  file.commit();
}

}  // namespace cvtmesh
