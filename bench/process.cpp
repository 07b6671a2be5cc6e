#include "process.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <stdexcept>

extern char** environ;

namespace cvtmesh::bench {

namespace fs = std::filesystem;

Process spawn(const std::vector<std::string>& argv, const fs::path& stdout_file) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, stdout_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  const auto t0 = std::chrono::steady_clock::now();
  pid_t pid = 0;
  const int err = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (err != 0) throw std::runtime_error("cannot start " + argv[0]);
  int status = 0;
  struct rusage usage {};
  if (wait4(pid, &status, 0, &usage) != pid) throw std::runtime_error("lost the process of " + argv[0]);
  Process p;
  p.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  p.cpu = usage.ru_utime.tv_sec + 1e-6 * usage.ru_utime.tv_usec + usage.ru_stime.tv_sec + 1e-6 * usage.ru_stime.tv_usec;
  p.peak_rss_mib = usage.ru_maxrss / 1024.0;
  std::ifstream in(stdout_file);
  std::stringstream s;
  s << in.rdbuf();
  p.out = s.str();
  std::string command;
  for (const std::string& a : argv) command += (command.empty() ? "" : " ") + a;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error("`" + command + "` failed (exit " + std::to_string(WEXITSTATUS(status)) + ")");
  return p;
}

std::string cvtmesh_program() { return (fs::canonical("/proc/self/exe").parent_path() / "cvtmesh").string(); }

}  // namespace cvtmesh::bench
