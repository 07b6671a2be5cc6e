// Whitespace tokens of a text file with their line numbers, for the readers:
// every error names the file, the line and what was expected.
#pragma once
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cvtmesh/engine/error.hpp"

namespace cvtmesh {

/// Whether path ends with extension (".stl"), ignoring case.
inline bool has_extension(const std::string& path, const std::string& extension) {
  if (path.size() < extension.size()) return false;
  return std::equal(extension.rbegin(), extension.rend(), path.rbegin(),
                    [](char e, char c) { return e == std::tolower(static_cast<unsigned char>(c)); });
}

// '#' starts a comment unless `comments` is false.
class Tokens {
 public:
  /// skip: lines at the start that are not tokenised.
  explicit Tokens(const std::string& path, bool comments = true, int skip = 0) : path_(path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot open file");
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
      if (++number <= skip) continue;
      if (const auto hash = line.find('#'); comments && hash != std::string::npos) line.resize(hash);
      std::istringstream words(line);
      std::string w;
      while (words >> w) tok_.push_back({w, number});
    }
    if (tok_.empty()) throw InputError(path + ": file is empty");
  }
  bool done() const { return pos_ >= tok_.size(); }
  int line() const { return done() ? (tok_.empty() ? 0 : tok_.back().line) : tok_[pos_].line; }
  [[noreturn]] void fail(const std::string& expected) const {
    throw InputError(path_ + ":" + std::to_string(line()) + ": expected " + expected +
                     (done() ? " but the file ended" : " but found '" + tok_[pos_].text + "'"));
  }
  /// The token `ahead` places after the current one ("" past the end).
  const std::string& peek(std::size_t ahead = 0) const {
    static const std::string none;
    return pos_ + ahead >= tok_.size() ? none : tok_[pos_ + ahead].text;
  }
  std::string word(const std::string& what) {
    if (done()) fail(what);
    return tok_[pos_++].text;
  }
  long integer(const std::string& what) {
    if (done()) fail(what);
    const std::string& t = tok_[pos_].text;
    char* end = nullptr;
    errno = 0;
    const long v = std::strtol(t.c_str(), &end, 10);
    if (end == t.c_str() || *end != '\0' || errno == ERANGE) fail(what);
    ++pos_;
    return v;
  }
  double real(const std::string& what) {
    if (done()) fail(what);
    const std::string& t = tok_[pos_].text;
    char* end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    if (end == t.c_str() || *end != '\0' || !std::isfinite(v)) fail(what);
    ++pos_;
    return v;
  }
  long count(const std::string& what, long max = 100000000) {
    const int at = line();
    const long n = integer(what);
    if (n < 0 || n > max)
      throw InputError(path_ + ":" + std::to_string(at) + ": " + what + " " + std::to_string(n) +
                       " is out of range");
    return n;
  }

 private:
  struct Tok {
    std::string text;
    int line;
  };
  std::string path_;
  std::vector<Tok> tok_;
  std::size_t pos_ = 0;
};

}  // namespace cvtmesh
