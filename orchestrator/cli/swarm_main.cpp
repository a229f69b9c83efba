// The `swarm` command line: one subcommand per file (commands.hpp).
#include <exception>
#include <iostream>

#include "commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"swarmsim: formation tracking with collision avoidance (de Jonge 2020) over DDS"};
  app.require_subcommand(1);
  swarmsim::cli::add_check_command(app);
  swarmsim::cli::add_run_command(app);
  swarmsim::cli::add_sweep_command(app);
  swarmsim::cli::add_margin_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "swarm: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
