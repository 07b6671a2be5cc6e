// Whitespace tokens of a text file with their line numbers: the one tokenizer
// of every text reader (TetGen, Medit, Gmsh, legacy VTK, STL, OFF, OBJ,
// seeds), so that every error names the file, the line and what was expected.
// Line-structured formats (Gmsh, seeds) read a line's tokens at once.
#pragma once
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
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

/// A token's text as a long (base 10) or a finite double; false if it is not one.
inline bool parse_number(const std::string& t, long& v) {
  char* end = nullptr;
  errno = 0;
  v = std::strtol(t.c_str(), &end, 10);
  return end != t.c_str() && *end == '\0' && errno != ERANGE;
}
inline bool parse_number(const std::string& t, double& v) {
  char* end = nullptr;
  v = std::strtod(t.c_str(), &end);
  return end != t.c_str() && *end == '\0' && std::isfinite(v);
}

// '#' starts a comment unless `comments` is false; with `quotes`, a "quoted
// text" is one token (quotes included) up to its closing quote on the line.
class Tokens {
 public:
  /// skip: lines at the start that are not tokenised.
  explicit Tokens(const std::string& path, bool comments = true, int skip = 0, bool quotes = false) : path_(path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot open file");
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
      if (++number <= skip) continue;
      for (std::size_t i = 0; i < line.size();) {
        const unsigned char c = static_cast<unsigned char>(line[i]);
        if (std::isspace(c)) {
          ++i;
          continue;
        }
        if (comments && c == '#') break;
        std::size_t end = i + 1;
        if (quotes && c == '"') {
          end = line.find('"', i + 1);
          end = end == std::string::npos ? line.size() : end + 1;
        } else {
          while (end < line.size() && !std::isspace(static_cast<unsigned char>(line[end])) &&
                 !(comments && line[end] == '#'))
            ++end;
        }
        tok_.push_back({line.substr(i, end - i), number});
        i = end;
      }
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
  /// The line of the token read last (0 before any).
  int last_line() const { return pos_ == 0 ? 0 : tok_[pos_ - 1].line; }
  /// Fails naming the line of the token read last.
  [[noreturn]] void fail_last(const std::string& expected) const {
    throw InputError(path_ + ":" + std::to_string(last_line()) + ": expected " + expected);
  }
  std::string word(const std::string& what) {
    if (done()) fail(what);
    return tok_[pos_++].text;
  }
  /// Reads a word that must be `keyword`.
  void expect(const std::string& keyword) {
    if (word(keyword) != keyword) fail_last(keyword);
  }
  long integer(const std::string& what) { return number<long>(what); }
  double real(const std::string& what) { return number<double>(what); }
  /// The current token as a long or a finite double.
  template <class T>
  T number(const std::string& what) {
    if (done()) fail(what);
    T v{};
    if (!parse_number(tok_[pos_].text, v)) fail(what);
    ++pos_;
    return v;
  }
  /// The tokens left on the current token's line, read as numbers of type T:
  /// at least `at_least` of them. line: what the line is (for a file that
  /// ended); format: what it should hold.
  template <class T>
  std::vector<T> line_numbers(const std::string& line, const std::string& format, std::size_t at_least = 1) {
    if (done()) fail(line);
    const int at = tok_[pos_].line;
    std::vector<T> v;
    for (; !done() && tok_[pos_].line == at; ++pos_) {
      T x{};
      if (!parse_number(tok_[pos_].text, x)) fail(format);
      v.push_back(x);
    }
    if (v.size() < at_least) fail_last(format);
    return v;
  }
  /// The tokens left on the current token's line (none at the end).
  std::vector<std::string> line_words() {
    std::vector<std::string> w;
    for (const int at = line(); !done() && tok_[pos_].line == at; ++pos_) w.push_back(tok_[pos_].text);
    return w;
  }
  /// Skips to the first token whose text is `word` and reads it; false if none.
  bool skip_past(const std::string& word) {
    while (!done())
      if (tok_[pos_++].text == word) return true;
    return false;
  }
  /// A count read from a header. tokens_each > 0: each counted item takes at
  /// least that many tokens, so the count must fit in the tokens left (a header
  /// may announce far more than the file holds; nothing is allocated for it).
  long count(const std::string& what, long max = 100000000, long tokens_each = 0) {
    const int at = line();
    const long n = integer(what);
    if (n < 0 || n > max)
      throw InputError(path_ + ":" + std::to_string(at) + ": " + what + " " + std::to_string(n) +
                       " is out of range");
    check_fits(n, tokens_each, what, at);
    return n;
  }
  /// Throws unless n items of tokens_each tokens each fit in the tokens left
  /// (for a count whose item size the header gives after it).
  void check_fits(long n, long tokens_each, const std::string& what, int at) const {
    const long left = static_cast<long>(tok_.size() - pos_);
    if (tokens_each > 0 && n > left / tokens_each)
      throw InputError(path_ + ":" + std::to_string(at) + ": " + what + " " + std::to_string(n) +
                       " is more than the file holds (the file ended after " + std::to_string(left) +
                       " more tokens, at least " + std::to_string(tokens_each) + " per item)");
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
