// The fuzz targets' inputs for formats of several files (fuzz/read_format.cpp):
// the files in order, separated by lines "%%". Shared by the targets and by
// the tests that read back the inputs they found.
#pragma once
#include <string>
#include <vector>

namespace cvtmesh::test {

/// The n files of a fuzz input; empty where the input has fewer.
inline std::vector<std::string> fuzz_input_parts(const std::string& input, std::size_t n) {
  std::vector<std::string> out(n);
  std::size_t begin = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t end = k + 1 < n ? input.find("\n%%\n", begin) : std::string::npos;
    out[k] = input.substr(begin, end == std::string::npos ? std::string::npos : end + 1 - begin);
    if (end == std::string::npos) break;
    begin = end + 4;
  }
  return out;
}

}  // namespace cvtmesh::test
