#include "memory_budget.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

namespace cvtmesh {

namespace {
// Measured peaks (/usr/bin/time -v of cvtmesh run, README "Memory"): a few KB
// per seed (the Delaunay triangulation, the diagram's cells, the solver's
// history and the mesh), a fixed start-up cost, and the VOI's tetrahedra with
// their search trees. Rounded up: the check must not refuse a run that fits.
constexpr double bytes_per_seed = 4096;
constexpr double bytes_per_tet = 1024;
constexpr double base_bytes = 200.0 * (1 << 20);

std::string gib(double bytes) {
  std::ostringstream s;
  s.precision(3);
  s << bytes / (1024.0 * 1024 * 1024) << " GiB";
  return s.str();
}
}  // namespace

std::uint64_t estimated_peak_bytes(const Domain& domain, const Options& options) {
  double seeds = options.initial_seeds.empty() ? options.seeds : static_cast<double>(options.initial_seeds.size());
  if (options.method == Method::Hierarchical && options.hierarchical.preprocess == Preprocess::Seeds)  // the box around the VOI is filled too
    seeds *= domain.bounding_box().volume() / domain.volume();
  return static_cast<std::uint64_t>(base_bytes + bytes_per_seed * seeds +
                                    bytes_per_tet * static_cast<double>(domain.tets().size()));
}

std::uint64_t available_memory_bytes() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  std::uint64_t kb = 0;
  while (in >> key) {
    if (key == "MemAvailable:" && in >> kb) return kb * 1024;
    in.ignore(1 << 10, '\n');
  }
  return 0;
}

void check_memory(const Domain& domain, const Options& options) {
  if (!options.check_memory) return;
  const std::uint64_t available = available_memory_bytes();
  const std::uint64_t need = estimated_peak_bytes(domain, options);
  if (available > 0 && need > available)
    throw InputError("this run needs about " + gib(static_cast<double>(need)) + " of memory and " +
                     gib(static_cast<double>(available)) +
                     " are available; use fewer seeds, or skip this check (--no-memory-check)");
}

}  // namespace cvtmesh
