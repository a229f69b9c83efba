#pragma once
// The `swarm` subcommands. Each lives in its own file as one add_<name>_command(CLI::App&) that
// registers the subcommand and its callback; swarm_main.cpp calls them all.
#include <CLI/CLI.hpp>

namespace swarmsim::cli {

// Exit codes shared by the subcommands. A callback fails by throwing CLI::RuntimeError(code),
// which CLI::App::exit() turns into the process exit code without printing anything more.
inline constexpr int kExitRunFailed = 1;        // the run failed (I/O, the plant died: what was recorded is written, marked failed)
inline constexpr int kExitInvalidScenario = 2;  // a scenario file failed to load or validate
inline constexpr int kExitUsage = 3;            // bad arguments the parser could not catch (e.g. --out exists)
inline constexpr int kExitCollision = 4;        // --fail-on-collision and a pair came closer than 2 r
inline constexpr int kExitAgentLost = 5;        // dds: an agent was lost mid-run; the others flew on, results written
inline constexpr int kExitInterrupted = 130;    // SIGINT/SIGTERM: nothing was written

// `swarm check FILE...`: load and validate scenario files without running them.
void add_check_command(CLI::App& app);
// `swarm run FILE`: run a scenario, write results/<run-id>/, print the summary.
void add_run_command(CLI::App& app);
// `swarm sweep FILE --grid KEY=v1,... --seeds N`: grid x seeds in forked runs -> sweep.csv, summary.csv.
void add_sweep_command(CLI::App& app);
// `swarm margin FILE --vary KEY`: bisection for the smallest value of KEY at which it collides.
void add_margin_command(CLI::App& app);

}  // namespace swarmsim::cli
