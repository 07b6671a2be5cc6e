// The subcommands of cvtmesh (run, energy, check): each binds its options to
// its own arguments and acts on them once the command line is parsed.
#pragma once
#include <CLI/CLI.hpp>
#include <functional>

namespace cvtmesh::cli {

struct Command {
  CLI::App* app;             ///< the subcommand, to test whether it was chosen
  std::function<int()> run;  ///< its exit status: 0 done, 1 an invalid result; throws InputError for bad input
};

Command add_run_command(CLI::App& app);
Command add_energy_command(CLI::App& app);
Command add_check_command(CLI::App& app);

}  // namespace cvtmesh::cli
