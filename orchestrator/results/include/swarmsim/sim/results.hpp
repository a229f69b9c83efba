#pragma once
// A finished run -> results/<run-id>/ (whole or not at all) and the one-screen summary.
#include <filesystem>
#include <string>

#include "swarmsim/scenario/scenario.hpp"
#include "swarmsim/sim/run_output.hpp"

namespace swarmsim::sim {

// Writes scenario.yaml (as run), trajectories.csv (if recorded), metrics.json, links.json into
// `dir` atomically. Throws std::runtime_error naming the file on failure (nothing is left then).
void write_results(const std::filesystem::path& dir, const Scenario& s, const RunOutput& out);

// One screen: min distance, collisions, per-drone RMS (4.15), first reach, final errors, speed.
std::string format_summary(const nlohmann::json& metrics);

}  // namespace swarmsim::sim
