// Test inputs written to /tmp, one file name per test case.
#pragma once
#include <fstream>
#include <string>

namespace cvtmesh::test {

inline std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = "/tmp/cvtmesh_test_" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

}  // namespace cvtmesh::test
