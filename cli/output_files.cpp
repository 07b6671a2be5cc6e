#include "output_files.hpp"

#include <unistd.h>

#include <filesystem>

#include "cvtmesh/engine/error.hpp"
#include "cvtmesh/io/atomic_file.hpp"

namespace cvtmesh::cli {

void check_writable(const std::string& path, const char* option) {
  if (path.empty()) return;
  const std::filesystem::path parent = std::filesystem::absolute(path).parent_path();
  if (!std::filesystem::is_directory(parent) || ::access(parent.c_str(), W_OK) != 0)
    throw InputError(std::string(option) + " " + path + ": the directory " + parent.string() +
                     " does not exist or is not writable");
}

void write_text(const std::string& path, const std::string& text) {
  AtomicFile f(path);
  f.stream() << text;
  f.commit();
}

}  // namespace cvtmesh::cli
