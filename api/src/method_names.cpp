// The names of the API's enumerations, as the command line and the report spell them.
#include <array>
#include <utility>

#include "cvtmesh/cvtmesh.hpp"

namespace cvtmesh {

namespace {

constexpr std::array<std::pair<Method, const char*>, 3> kMethods{
    {{Method::Exact, "exact"}, {Method::Hierarchical, "hierarchical"}, {Method::LevyLiu, "levy-liu"}}};
constexpr std::array<std::pair<Preprocess, const char*>, 3> kPreprocess{
    {{Preprocess::Seeds, "seeds"}, {Preprocess::Density, "density"}, {Preprocess::None, "none"}}};

template <class Enum, std::size_t N>
const char* name_of(const std::array<std::pair<Enum, const char*>, N>& names, Enum e) {
  for (const auto& [value, name] : names)
    if (value == e) return name;
  return "?";
}

template <class Enum, std::size_t N>
Enum parse(const std::array<std::pair<Enum, const char*>, N>& names, const std::string& text, const char* what) {
  std::string expected;
  for (const auto& [value, name] : names) {
    if (text == name) return value;
    expected += (expected.empty() ? "" : ", ") + std::string(name);
  }
  throw InputError("unknown " + std::string(what) + " '" + text + "' (expected " + expected + ")");
}

}  // namespace

const char* to_string(Method m) { return name_of(kMethods, m); }
const char* to_string(Preprocess p) { return name_of(kPreprocess, p); }
Method parse_method(const std::string& text) { return parse(kMethods, text, "method"); }
Preprocess parse_preprocess(const std::string& text) { return parse(kPreprocess, text, "preprocessing"); }

}  // namespace cvtmesh
