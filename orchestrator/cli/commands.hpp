#pragma once
// The `swarm` subcommands. Each lives in its own file as one add_<name>_command(CLI::App&) that
// registers the subcommand and its callback; swarm_main.cpp calls them all.
#include <CLI/CLI.hpp>

namespace swarmsim::cli {

// Exit codes shared by the subcommands. A callback fails by throwing CLI::RuntimeError(code),
// which CLI::App::exit() turns into the process exit code without printing anything more.
inline constexpr int kExitInvalidScenario = 2;  // a scenario file failed to load or validate

// `swarm check FILE...`: load and validate scenario files without running them.
void add_check_command(CLI::App& app);

}  // namespace swarmsim::cli
