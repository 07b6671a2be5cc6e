#include "cvtmesh/io/atomic_file.hpp"

#include "cvtmesh/engine/error.hpp"

#include <cstdio>
#include <stdexcept>
#include <unistd.h>

namespace cvtmesh {

AtomicFile::AtomicFile(std::string path)
    : path_(std::move(path)), tmp_(path_ + ".tmp" + std::to_string(::getpid())) {
  out_.open(tmp_, std::ios::binary | std::ios::trunc);
  if (!out_) throw InputError(path_ + ": cannot write (temporary file " + tmp_ + ")");
}

AtomicFile::~AtomicFile() {
  if (!done_) {
    out_.close();
    std::remove(tmp_.c_str());
  }
}

void AtomicFile::commit() {
  out_.flush();
  const bool ok = static_cast<bool>(out_);
  out_.close();
  if (!ok || std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    std::remove(tmp_.c_str());
    done_ = true;
    throw InputError(path_ + ": writing failed");
  }
  done_ = true;
}

}  // namespace cvtmesh
