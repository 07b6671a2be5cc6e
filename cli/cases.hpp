// The paper's test cases as presets of the command line (each option overridable).
#pragma once
#include <string>
#include <vector>

namespace cvtmesh::cli {

struct Case {
  std::string name;
  std::string domain;
  std::string field;
  int seeds;
  int p;
  std::string what;
  bool by_region = false;  ///< seeds is per region: each region meshed on its own (--seeds-per-region)
};

/// Every preset, in the order --help lists them.
const std::vector<Case>& cases();
/// Throws InputError for an unknown name.
const Case& find_case(const std::string& name);

}  // namespace cvtmesh::cli
