#include "region_seeds.hpp"

#include <sstream>
#include <vector>

#include "cvtmesh/engine/error.hpp"
#include "cvtmesh/engine/subdomain.hpp"

namespace cvtmesh::cli {

std::map<int, int> parse_region_seeds(const std::string& spec, const Domain& domain) {
  auto fail = [&](const std::string& why) { throw InputError("--seeds-per-region '" + spec + "': " + why); };
  auto count = [&](const std::string& s) {
    std::size_t used = 0;
    long long n = 0;
    try {
      n = std::stoll(s, &used);
    } catch (const std::exception&) {
      fail("'" + s + "' is not a number of seeds");
    }
    if (used != s.size() || n < 1 || n > 50000000) fail("'" + s + "' is not a number of seeds in 1..50,000,000");
    return static_cast<int>(n);
  };
  const std::vector<int> ids = region_ids(domain);
  std::vector<std::string> items;
  std::stringstream ss(spec);
  for (std::string item; std::getline(ss, item, ',');) items.push_back(item);
  if (spec.empty() || spec.back() == ',') fail("empty item");
  std::map<int, int> out;
  if (items.size() == 1 && items[0].find(':') == std::string::npos) {
    for (int id : ids) out[id] = count(items[0]);
    return out;
  }
  const bool by_id = items[0].find(':') != std::string::npos;
  if (!by_id && items.size() != ids.size())
    fail(std::to_string(items.size()) + " counts for the " + std::to_string(ids.size()) + " regions of the domain");
  for (std::size_t k = 0; k < items.size(); ++k) {
    const std::size_t colon = items[k].find(':');
    if ((colon != std::string::npos) != by_id) fail("give every count with its region id, or none");
    if (!by_id) {
      out[ids[k]] = count(items[k]);
      continue;
    }
    const std::string id = items[k].substr(0, colon);
    std::size_t used = 0;
    int region = 0;
    try {
      region = std::stoi(id, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (id.empty() || used != id.size()) fail("'" + id + "' is not a region id");
    if (!out.emplace(region, count(items[k].substr(colon + 1))).second) fail("region " + id + " given twice");
  }
  return out;
}

}  // namespace cvtmesh::cli
