// Files written by tests: each test process writes under a directory of its
// own (mkdtemp in $TMPDIR, removed when the process ends), so that test cases
// run concurrently, and the sanitizer build beside the plain one, never share
// a file.
#pragma once
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace cvtmesh::test {

class ScratchDirectory {
 public:
  ScratchDirectory() {
    std::string pattern = (std::filesystem::temp_directory_path() / "cvtmesh_test_XXXXXX").string();
    if (!::mkdtemp(pattern.data())) throw std::runtime_error("cannot make a directory like " + pattern);
    path_ = pattern;
  }
  ~ScratchDirectory() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// The path of `name` in this process's scratch directory.
inline std::string scratch(const std::string& name) {
  static const ScratchDirectory directory;
  return directory.path() + "/" + name;
}

inline std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = scratch(name);
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

}  // namespace cvtmesh::test
