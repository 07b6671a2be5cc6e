// cvtmesh: the command line over the C++ API.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <exception>
#include <iterator>
#include <iostream>

#include "commands.hpp"
#include "cvtmesh/engine/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"cvtmesh: anisotropic centroidal Voronoi tessellations of tetrahedral volumes"};
  app.require_subcommand(1);
  const cvtmesh::cli::Command commands[] = {cvtmesh::cli::add_run_command(app), cvtmesh::cli::add_energy_command(app),
                                            cvtmesh::cli::add_check_command(app)};
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "cvtmesh: error: " << e.what() << "\n";
    return 2;
  }
  try {
    // require_subcommand(1): the parse has chosen exactly one.
    const auto chosen = std::find_if(std::begin(commands), std::end(commands),
                                     [](const cvtmesh::cli::Command& c) { return static_cast<bool>(*c.app); });
    return chosen->run();
  } catch (const cvtmesh::InputError& e) {
    std::cerr << "cvtmesh: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "cvtmesh: error: " << e.what() << "\n";
    return 3;
  }
}
