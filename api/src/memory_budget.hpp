// The up-front memory check of a run: an estimate of its peak resident memory
// against what the machine has available.
#pragma once
#include <cstdint>

#include "cvtmesh/cvtmesh.hpp"

namespace cvtmesh {

/// Peak resident bytes of mesh(domain, field, options), from the seeds it
/// will optimise (the bounding box's for the hierarchical method) and the VOI.
std::uint64_t estimated_peak_bytes(const Domain& domain, const Options& options);

/// MemAvailable of /proc/meminfo, or 0 when unknown.
std::uint64_t available_memory_bytes();

/// Throws InputError with both figures when the estimate exceeds what is available.
void check_memory(const Domain& domain, const Options& options);

}  // namespace cvtmesh
