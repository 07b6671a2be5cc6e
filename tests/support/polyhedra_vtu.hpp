// Hand-made VTU files of polyhedra for the readers' and check's tests.
#pragma once
#include <algorithm>
#include <array>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

namespace cvtmesh::test {

// VTU of polyhedra given as face loops (each cell's faces oriented outwards).
inline std::string polyhedra_vtu(const std::vector<std::array<double, 3>>& points,
                          const std::vector<std::vector<std::vector<int>>>& cells) {
  std::ostringstream s;
  s << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\">\n<UnstructuredGrid>\n"
    << "<Piece NumberOfPoints=\"" << points.size() << "\" NumberOfCells=\"" << cells.size() << "\">\n<Points>\n"
    << "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const auto& p : points) s << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  s << "</DataArray>\n</Points>\n<Cells>\n";
  std::ostringstream conn, off, types, faces, faceoff;
  long nconn = 0, nfaces = 0;
  for (const auto& cell : cells) {
    std::vector<int> pts;
    faces << cell.size() << ' ';
    ++nfaces;
    for (const auto& f : cell) {
      faces << f.size() << ' ';
      ++nfaces;
      for (int v : f) {
        faces << v << ' ';
        ++nfaces;
        if (std::find(pts.begin(), pts.end(), v) == pts.end()) pts.push_back(v);
      }
    }
    for (int v : pts) conn << v << ' ';
    nconn += static_cast<long>(pts.size());
    off << nconn << ' ';
    types << "42 ";
    faceoff << nfaces << ' ';
  }
  auto array = [&](const char* name, const std::string& v) {
    s << "<DataArray type=\"Int64\" Name=\"" << name << "\" format=\"ascii\">\n" << v << "\n</DataArray>\n";
  };
  array("connectivity", conn.str());
  array("offsets", off.str());
  array("types", types.str());
  array("faces", faces.str());
  array("faceoffsets", faceoff.str());
  s << "</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  return s.str();
}

// The faces of the box [x0,x1] x [y0,y1] x [0,1] over points indexed by pid(x, y, z).
inline std::vector<std::vector<int>> box_faces(const std::function<int(int, int, int)>& pid, int x0, int x1, int y0, int y1) {
  return {{pid(x0, y0, 0), pid(x0, y1, 0), pid(x1, y1, 0), pid(x1, y0, 0)},
          {pid(x0, y0, 1), pid(x1, y0, 1), pid(x1, y1, 1), pid(x0, y1, 1)},
          {pid(x0, y0, 0), pid(x1, y0, 0), pid(x1, y0, 1), pid(x0, y0, 1)},
          {pid(x0, y1, 0), pid(x0, y1, 1), pid(x1, y1, 1), pid(x1, y1, 0)},
          {pid(x0, y0, 0), pid(x0, y0, 1), pid(x0, y1, 1), pid(x0, y1, 0)},
          {pid(x1, y0, 0), pid(x1, y1, 0), pid(x1, y1, 1), pid(x1, y0, 1)}};
}

}  // namespace cvtmesh::test
