#include "cvtmesh/postprocess/openfoam_writer.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <stdexcept>
#include <unistd.h>

namespace cvtmesh {

namespace fs = std::filesystem;

namespace {

void header(std::ostream& out, const char* cls, const char* location, const char* object) {
  out << "FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       " << cls
      << ";\n    location    \"" << location << "\";\n    object      " << object << ";\n}\n\n";
}

std::ofstream open(const fs::path& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path.string() + ": cannot write");
  out.precision(17);
  return out;
}

void close(std::ofstream& out, const fs::path& path) {
  out.flush();
  if (!out) throw std::runtime_error(path.string() + ": writing failed");
}

void write_system(const fs::path& system) {
  const char* files[3][2] = {
      {"controlDict",
       "application     checkMesh;\nstartFrom       startTime;\nstartTime       0;\nstopAt          endTime;\n"
       "endTime         1;\ndeltaT          1;\nwriteControl    timeStep;\nwriteInterval   1;\n"},
      {"fvSchemes",
       "ddtSchemes { default steadyState; }\ngradSchemes { default Gauss linear; }\n"
       "divSchemes { default none; }\nlaplacianSchemes { default Gauss linear corrected; }\n"
       "interpolationSchemes { default linear; }\nsnGradSchemes { default corrected; }\n"},
      {"fvSolution", "solvers { }\nSIMPLE { nNonOrthogonalCorrectors 0; }\n"}};
  for (const auto& f : files) {
    const fs::path p = system / f[0];
    std::ofstream out = open(p);
    header(out, "dictionary", "system", f[0]);
    out << f[1];
    close(out, p);
  }
}

}  // namespace

void write_openfoam(const std::string& dir, const PolyMesh& mesh) {
  const fs::path target(dir);
  const fs::path tmp = target.string() + ".tmp" + std::to_string(::getpid());
  std::error_code ec;
  const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
  if (!fs::is_directory(parent, ec)) throw std::runtime_error(dir + ": the directory " + parent.string() + " does not exist");
  fs::remove_all(tmp, ec);
  try {
    const fs::path poly = tmp / "constant" / "polyMesh";
    fs::create_directories(poly);
    fs::create_directories(tmp / "system");
    write_system(tmp / "system");

    // Internal faces by (owner, neighbour), then the boundary faces.
    std::vector<int> order(mesh.face_count());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      const bool ia = mesh.neighbour[a] >= 0, ib = mesh.neighbour[b] >= 0;
      if (ia != ib) return ia;
      if (!ia) return false;
      return std::make_pair(mesh.owner[a], mesh.neighbour[a]) < std::make_pair(mesh.owner[b], mesh.neighbour[b]);
    });
    const std::size_t internal = static_cast<std::size_t>(
        std::count_if(mesh.neighbour.begin(), mesh.neighbour.end(), [](int n) { return n >= 0; }));

    {
      const fs::path p = poly / "points";
      std::ofstream out = open(p);
      header(out, "vectorField", "constant/polyMesh", "points");
      out << mesh.points.size() << "\n(\n";
      for (const Vec3& v : mesh.points) out << '(' << v.x() << ' ' << v.y() << ' ' << v.z() << ")\n";
      out << ")\n";
      close(out, p);
    }
    {
      const fs::path p = poly / "faces";
      std::ofstream out = open(p);
      header(out, "faceList", "constant/polyMesh", "faces");
      out << order.size() << "\n(\n";
      for (int f : order) {
        out << mesh.face_size(f) << '(';
        for (int k = 0; k < mesh.face_size(f); ++k) out << (k ? " " : "") << mesh.face_begin(f)[k];
        out << ")\n";
      }
      out << ")\n";
      close(out, p);
    }
    const std::string note = "nPoints:" + std::to_string(mesh.points.size()) + " nCells:" +
                             std::to_string(mesh.cell_count()) + " nFaces:" + std::to_string(order.size()) +
                             " nInternalFaces:" + std::to_string(internal);
    for (const char* name : {"owner", "neighbour"}) {
      const fs::path p = poly / name;
      std::ofstream out = open(p);
      out << "FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       labelList;\n"
          << "    note        \"" << note << "\";\n    location    \"constant/polyMesh\";\n    object      "
          << name << ";\n}\n\n";
      const bool own = name[0] == 'o';
      const std::size_t count = own ? order.size() : internal;
      out << count << "\n(\n";
      for (std::size_t k = 0; k < count; ++k) out << (own ? mesh.owner[order[k]] : mesh.neighbour[order[k]]) << '\n';
      out << ")\n";
      close(out, p);
    }
    {
      const fs::path p = poly / "boundary";
      std::ofstream out = open(p);
      header(out, "polyBoundaryMesh", "constant/polyMesh", "boundary");
      out << "1\n(\n    walls\n    {\n        type            wall;\n        inGroups        1(wall);\n"
          << "        nFaces          " << order.size() - internal << ";\n        startFace       " << internal
          << ";\n    }\n)\n";
      close(out, p);
    }
    // Swap the finished case in; a previous case at `dir` is replaced.
    const fs::path old = target.string() + ".old" + std::to_string(::getpid());
    if (fs::exists(target)) fs::rename(target, old);
    fs::rename(tmp, target);
    fs::remove_all(old, ec);
  } catch (const fs::filesystem_error& e) {
    fs::remove_all(tmp, ec);
    throw std::runtime_error(dir + ": " + e.what());
  } catch (...) {
    fs::remove_all(tmp, ec);
    throw;
  }
}

}  // namespace cvtmesh
