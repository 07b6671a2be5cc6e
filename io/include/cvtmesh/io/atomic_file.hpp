// Output files appear whole or not at all: written beside the target, renamed.
#pragma once
#include <fstream>
#include <string>

namespace cvtmesh {

class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();  ///< removes the temporary file unless commit() succeeded
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  std::ofstream& stream() { return out_; }
  void commit();  ///< flushes, checks, renames; throws InputError naming the path on failure

 private:
  std::string path_, tmp_;
  std::ofstream out_;
  bool done_ = false;
};

}  // namespace cvtmesh
