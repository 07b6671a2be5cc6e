// --seeds-per-region: the seed count of each region of the domain (Test 3).
#pragma once
#include <map>
#include <string>

#include "cvtmesh/engine/domain.hpp"

namespace cvtmesh::cli {

/// One count for every region ("N"), one per region in ascending order of id
/// ("N1,N2,..."), or by id ("ID:N,ID:N,..."). Throws InputError naming the
/// item at fault.
std::map<int, int> parse_region_seeds(const std::string& spec, const Domain& domain);

}  // namespace cvtmesh::cli
