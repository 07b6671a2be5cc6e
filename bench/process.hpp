// A measured child process: the suites that run `cvtmesh` itself (tables,
// scaling) time each run in a process of its own, so that its wall and CPU
// seconds and its peak RSS (wait4's rusage) are its own.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace cvtmesh::bench {

struct Process {
  double wall = 0, cpu = 0, peak_rss_mib = 0;
  std::string out;  ///< what it wrote on stdout
};

/// Runs argv[0] with argv, stdout to a file, stderr discarded; throws unless it exits 0.
Process spawn(const std::vector<std::string>& argv, const std::filesystem::path& stdout_file);

/// The cvtmesh program beside this one.
std::string cvtmesh_program();

}  // namespace cvtmesh::bench
