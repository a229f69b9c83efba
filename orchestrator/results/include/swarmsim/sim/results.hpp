#pragma once
// A finished run -> results/<run-id>/ (whole or not at all) and the one-screen summary.
#include <filesystem>
#include <string>

#include "swarmsim/scenario/scenario.hpp"
#include "swarmsim/sim/results_dir.hpp"
#include "swarmsim/sim/run_output.hpp"
#include "swarmsim/sim/trajectory_csv.hpp"

namespace swarmsim::sim {

// Writes scenario.yaml (as run), metrics.json, links.json and link_record.csv (if recorded) beside the trajectories.csv streamed
// into it (if recorded, finished first), and commits `dir`. Throws std::runtime_error naming the
// file on failure (nothing is left then).
void write_results(ResultsDir& dir, const Scenario& s, const RunOutput& out, TrajectorySink* trajectories);

// One screen: min distance, collisions, per-drone RMS (4.15), first reach, final errors, speed.
std::string format_summary(const nlohmann::json& metrics);
// The effective default link (preset, mode, delay, loss, stale policy) and how many overrides.
std::string links_summary(const Scenario& s);
// Its physics line(s): "physics: sane ..." or the sanity episodes (metrics.json sanity).
std::string sanity_summary(const nlohmann::json& metrics);

}  // namespace swarmsim::sim
