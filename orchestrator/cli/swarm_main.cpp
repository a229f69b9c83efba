// The `swarm` command line: one subcommand per file (commands.hpp).
#include <exception>
#include <iostream>
#include <string>

#include "commands.hpp"

namespace {

// One line for a parse error: "swarm [SUBCOMMAND]: WHAT" (CLI11's own text adds a --help hint line).
std::string usage_error_line(const CLI::App& app, const CLI::ParseError& e) {
  std::string line = "swarm";
  for (const CLI::App* sub : app.get_subcommands()) line += " " + sub->get_name();
  line += std::string(": ") + e.what();
  if (e.get_name() != "ExtrasError")  // e.g. "A subcommand is required" for `swarm fly`
    for (const std::string& arg : app.remaining()) line += " (not understood: '" + arg + "')";
  for (char& c : line)
    if (c == '\n') c = ' ';
  return line;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"swarmsim: formation tracking with collision avoidance (de Jonge 2020) over DDS"};
  app.require_subcommand(1);
  swarmsim::cli::add_check_command(app);
  swarmsim::cli::add_run_command(app);
  swarmsim::cli::add_sweep_command(app);
  swarmsim::cli::add_margin_command(app);
  swarmsim::cli::add_view_command(app);
  swarmsim::cli::add_export_command(app);
  swarmsim::cli::add_test_command(app);
  swarmsim::cli::add_echo_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::RuntimeError& e) {
    return e.get_exit_code();  // a subcommand failed and said why
  } catch (const CLI::ParseError& e) {
    std::cerr << usage_error_line(app, e) << "\n";
    return swarmsim::kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "swarm: " << e.what() << "\n";
    return swarmsim::kExitFailed;
  }
  return 0;
}
