#include "cvtmesh/io/openfoam_writer.hpp"

#include "cvtmesh/engine/error.hpp"

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <stdexcept>
#include <unistd.h>

namespace cvtmesh {

namespace fs = std::filesystem;

namespace {

struct Writer {
  bool binary;

  void header(std::ostream& out, const char* cls, const char* location, const char* object,
              const std::string& note = "") const {
    out << "FoamFile\n{\n    version     2.0;\n    format      " << (binary ? "binary" : "ascii") << ";\n";
    if (binary) out << "    arch        \"LSB;label=32;scalar=64\";\n";
    out << "    class       " << cls << ";\n";
    if (!note.empty()) out << "    note        \"" << note << "\";\n";
    out << "    location    \"" << location << "\";\n    object      " << object << ";\n}\n\n";
  }

  // A list of labels: "n\n(" then the values, then ")".
  void labels(std::ostream& out, const std::vector<std::int32_t>& v) const {
    out << v.size() << "\n(";
    if (binary) {
      out.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(std::int32_t)));
    } else {
      out << '\n';
      for (std::int32_t x : v) out << x << '\n';
    }
    out << ")\n";
  }
};

std::ofstream open(const fs::path& path) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw InputError(path.string() + ": cannot write");
  out.precision(17);
  return out;
}

void close(std::ofstream& out, const fs::path& path) {
  out.flush();
  if (!out) throw InputError(path.string() + ": writing failed");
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
  const Writer ascii{false};
  for (const auto& f : files) {
    const fs::path p = system / f[0];
    std::ofstream out = open(p);
    ascii.header(out, "dictionary", "system", f[0]);
    out << f[1];
    close(out, p);
  }
}

// An OpenFOAM word: letters, digits and _ . - only.
std::string patch_name(const PolyMesh& mesh, int label) {
  const auto it = mesh.label_name.find(label);
  std::string name = it != mesh.label_name.end() ? it->second
                     : label == 0                 ? "walls"
                                                  : "surface" + std::to_string(label);
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '.' && c != '-') c = '_';
  if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0]))) name = "patch_" + name;
  return name;
}

}  // namespace

void write_openfoam(const std::string& dir, const PolyMesh& mesh, bool binary) {
  const Writer w{binary};
  const fs::path target(dir);
  const fs::path tmp = target.string() + ".tmp" + std::to_string(::getpid());
  std::error_code ec;
  const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
  if (!fs::is_directory(parent, ec)) throw InputError(dir + ": the directory " + parent.string() + " does not exist");
  fs::remove_all(tmp, ec);
  try {
    const fs::path poly = tmp / "constant" / "polyMesh";
    fs::create_directories(poly);
    fs::create_directories(tmp / "system");
    write_system(tmp / "system");

    // Internal faces by (owner, neighbour), then the boundary faces by label.
    auto key = [&](int f) {
      return mesh.neighbour[f] >= 0 ? std::make_tuple(0, mesh.owner[f], mesh.neighbour[f])
                                    : std::make_tuple(1, mesh.face_label[f], 0);
    };
    std::vector<int> order(mesh.face_count());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return key(a) < key(b); });
    const std::size_t internal = static_cast<std::size_t>(
        std::count_if(mesh.neighbour.begin(), mesh.neighbour.end(), [](int n) { return n >= 0; }));

    {
      const fs::path p = poly / "points";
      std::ofstream out = open(p);
      w.header(out, "vectorField", "constant/polyMesh", "points");
      out << mesh.points.size() << "\n(";
      if (binary) {
        for (const Vec3& v : mesh.points) out.write(reinterpret_cast<const char*>(v.data()), 3 * sizeof(double));
      } else {
        out << '\n';
        for (const Vec3& v : mesh.points) out << '(' << v.x() << ' ' << v.y() << ' ' << v.z() << ")\n";
      }
      out << ")\n";
      close(out, p);
    }
    {
      const fs::path p = poly / "faces";
      std::ofstream out = open(p);
      if (binary) {
        // faceCompactList: the offsets, then all point labels.
        w.header(out, "faceCompactList", "constant/polyMesh", "faces");
        std::vector<std::int32_t> offsets = {0}, points;
        for (int f : order) {
          points.insert(points.end(), mesh.face_begin(f), mesh.face_begin(f) + mesh.face_size(f));
          offsets.push_back(static_cast<std::int32_t>(points.size()));
        }
        w.labels(out, offsets);
        out << '\n';
        w.labels(out, points);
      } else {
        w.header(out, "faceList", "constant/polyMesh", "faces");
        out << order.size() << "\n(\n";
        for (int f : order) {
          out << mesh.face_size(f) << '(';
          for (int k = 0; k < mesh.face_size(f); ++k) out << (k ? " " : "") << mesh.face_begin(f)[k];
          out << ")\n";
        }
        out << ")\n";
      }
      close(out, p);
    }
    const std::string note = "nPoints:" + std::to_string(mesh.points.size()) + " nCells:" +
                             std::to_string(mesh.cell_count()) + " nFaces:" + std::to_string(order.size()) +
                             " nInternalFaces:" + std::to_string(internal);
    for (const char* name : {"owner", "neighbour"}) {
      const fs::path p = poly / name;
      std::ofstream out = open(p);
      w.header(out, "labelList", "constant/polyMesh", name, note);
      const bool own = name[0] == 'o';
      std::vector<std::int32_t> v(own ? order.size() : internal);
      for (std::size_t k = 0; k < v.size(); ++k) v[k] = own ? mesh.owner[order[k]] : mesh.neighbour[order[k]];
      w.labels(out, v);
      close(out, p);
    }
    {
      // One patch per run of equal labels among the boundary faces.
      std::vector<std::pair<int, std::size_t>> patches;  // label, start
      for (std::size_t k = internal; k < order.size(); ++k)
        if (patches.empty() || mesh.face_label[order[k]] != patches.back().first)
          patches.emplace_back(mesh.face_label[order[k]], k);
      const fs::path p = poly / "boundary";
      std::ofstream out = open(p);
      Writer{false}.header(out, "polyBoundaryMesh", "constant/polyMesh", "boundary");
      out << patches.size() << "\n(\n";
      for (std::size_t i = 0; i < patches.size(); ++i) {
        const std::size_t end = i + 1 < patches.size() ? patches[i + 1].second : order.size();
        out << "    " << patch_name(mesh, patches[i].first) << "\n    {\n        type            wall;\n"
            << "        inGroups        1(wall);\n        nFaces          " << end - patches[i].second
            << ";\n        startFace       " << patches[i].second << ";\n    }\n";
      }
      out << ")\n";
      close(out, p);
    }
    std::vector<int> regions = mesh.cell_region;
    std::sort(regions.begin(), regions.end());
    regions.erase(std::unique(regions.begin(), regions.end()), regions.end());
    if (regions.size() > 1) {
      // One cellZone per region, named region<id> (always ASCII).
      const fs::path p = poly / "cellZones";
      std::ofstream out = open(p);
      Writer{false}.header(out, "regIOobject", "constant/polyMesh", "cellZones");
      out << regions.size() << "\n(\n";
      for (int r : regions) {
        std::vector<std::int32_t> cells;
        for (int c = 0; c < mesh.cell_count(); ++c)
          if (mesh.cell_region[c] == r) cells.push_back(c);
        out << "region" << r << "\n{\n    type            cellZone;\n    cellLabels      List<label> ";
        Writer{false}.labels(out, cells);
        out << ";\n}\n";
      }
      out << ")\n";
      close(out, p);
    }
    // Swap the finished case in; a previous case at `dir` is replaced.
    const fs::path old = target.string() + ".old" + std::to_string(::getpid());
    if (fs::exists(target)) fs::rename(target, old);
    fs::rename(tmp, target);
    fs::remove_all(old, ec);
  } catch (const fs::filesystem_error& e) {
    fs::remove_all(tmp, ec);
    throw InputError(dir + ": " + e.what());
  } catch (...) {
    fs::remove_all(tmp, ec);
    throw;
  }
}

}  // namespace cvtmesh
