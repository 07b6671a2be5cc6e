// A libFuzzer target for one reader, named by CVTMESH_FUZZ_FORMAT:
// the input becomes a file of that format (or, for the formats of several
// files, the files in order, separated by lines "%%"), which the reader must
// read or reject with InputError. Anything else, a crash, another exception, a
// sanitizer report, a leak or a hang, is a finding. What `cvtmesh check` does
// with a polyhedral mesh it read (closure and shape checks) is fuzzed with it.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <unistd.h>

#include "cvtmesh/engine/error.hpp"
#include "cvtmesh/io/domain_io.hpp"
#include "cvtmesh/io/polymesh_io.hpp"
#include "cvtmesh/io/seeds_io.hpp"
#include "cvtmesh/io/surface_io.hpp"
#include "cvtmesh/io/vtk_io.hpp"
#include "cvtmesh/postprocess/mesh_check.hpp"
#include "support/fuzz_input.hpp"

namespace fs = std::filesystem;

namespace {

// A directory of this process's own, for the files a reader opens.
const fs::path& work_dir() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("cvtmesh-fuzz-" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

std::string write(const std::string& name, const std::string& bytes) {
  const fs::path path = work_dir() / name;
  std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return path.string();
}

void check_polymesh(const std::string& path) {
  std::vector<std::string> problems;
  const cvtmesh::PolyMesh mesh = cvtmesh::read_polymesh(path, problems);
  cvtmesh::check_mesh(mesh, 0.0);
  cvtmesh::check_shapes(mesh);
}

using Reader = std::function<void(const std::string&)>;

// A reader of one file, written with `name` so that its extension is right.
template <class Read>
Reader one_file(const char* name, Read read) {
  return [name, read](const std::string& input) { read(write(name, input)); };
}

const Reader& reader(const std::string& format) {
  using namespace cvtmesh;
  static const std::map<std::string, Reader> readers = {
      {"medit", one_file("in.mesh", read_medit)},
      {"gmsh", one_file("in.msh", read_gmsh)},
      {"vtu", one_file("in.vtu", read_vtk)},
      {"vtk", one_file("in.vtk", read_vtk)},
      {"stl", one_file("in.stl", read_surface)},
      {"off", one_file("in.off", read_surface)},
      {"obj", one_file("in.obj", read_surface)},
      {"seeds", one_file("in.txt", read_points)},
      {"polymesh_vtu", one_file("mesh.vtu", check_polymesh)},
      {"tetgen",
       [](const std::string& input) {
         const auto p = test::fuzz_input_parts(input, 2);
         write("in.ele", p[1]);
         read_tetgen(write("in.node", p[0]));
       }},
      {"polymesh_openfoam", [](const std::string& input) {
         const char* names[] = {"points", "faces", "owner", "neighbour", "boundary", "cellZones"};
         const auto p = test::fuzz_input_parts(input, 6);
         fs::create_directories(work_dir() / "polyMesh");
         fs::remove(work_dir() / "polyMesh" / "cellZones");
         for (int k = 0; k < 6; ++k)
           if (k < 5 || !p[k].empty()) write(std::string("polyMesh/") + names[k], p[k]);  // cellZones is optional
         check_polymesh((work_dir() / "polyMesh").string());
       }}};
  return readers.at(format);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    static const Reader& read = reader(CVTMESH_FUZZ_FORMAT);
    read(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const cvtmesh::InputError&) {
    // A clear rejection is the expected answer to a malformed file.
  }
  return 0;
}
