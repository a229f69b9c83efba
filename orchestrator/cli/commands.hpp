#pragma once
// The `swarm` subcommands. Each lives in its own file as one add_<name>_command(CLI::App&) that
// registers the subcommand and its callback; swarm_main.cpp calls them all.
#include <CLI/CLI.hpp>

#include "swarmsim/core/exit_codes.hpp"

namespace swarmsim::cli {

// Exit codes: the table of core/exit_codes.hpp. A callback fails by throwing CLI::RuntimeError(code),
// which CLI::App::exit() turns into the process exit code without printing anything more.

// `swarm check FILE...`: load and validate scenario files without running them.
void add_check_command(CLI::App& app);
// `swarm run FILE`: run a scenario, write results/<run-id>/, print the summary.
void add_run_command(CLI::App& app);
// `swarm sweep FILE --grid KEY=v1,... --seeds N`: grid x seeds in forked runs -> sweep.csv, summary.csv.
void add_sweep_command(CLI::App& app);
// `swarm margin FILE --vary KEY`: bisection for the smallest value of KEY at which it collides.
void add_margin_command(CLI::App& app);
// `swarm view RUN_DIR`: one self-contained HTML page of a run.
void add_view_command(CLI::App& app);
// `swarm export RUN_DIR --mcap FILE`: the run as MCAP for Foxglove.
void add_export_command(CLI::App& app);

// `swarm test FILE...`: run scenarios, check their expect: sections, pass/fail table, JUnit XML.
void add_test_command(CLI::App& app);

// `swarm echo TOPIC`: print the decoded samples of a topic of a running dds run.
void add_echo_command(CLI::App& app);

// Registers the dds backend of sweeps and margins (sweep::register_backend): each run a lockstep dds
// run in its own partition, so its result equals the inproc one of the same scenario and seed.
void register_dds_backend();

}  // namespace swarmsim::cli
