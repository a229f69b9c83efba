#pragma once
// Scenario files (docs/SCENARIO.md) <-> swarmsim::Scenario, with strict validation.
// Positions are NED in metres: an altitude h is z = -h.
#include <cstddef>
#include <string>

#include "swarmsim/scenario/scenario.hpp"
#include "swarmsim/scenario/yaml_reader.hpp"

namespace swarmsim {

// A scenario file larger than this is refused before parsing (a drone takes about 400 bytes, so
// 20 000 drones fit; YAML parsing costs about 100 times the file's size in memory).
inline constexpr std::size_t kMaxScenarioFileBytes = std::size_t{8} << 20;

// Reads, parses and validates a scenario file. Throws ScenarioError naming file, line and key path
// for every problem, including an unreadable, non-regular or too large file (line 0) and a YAML
// syntax error.
Scenario load_scenario_file(const std::string& path);

// Same for YAML text in memory; `name_for_errors` stands for the file name in messages and is
// stored as Scenario::source_file.
Scenario load_scenario_string(const std::string& yaml, const std::string& name_for_errors);

// "The scenario as run": every key written out, every default explicit, one entry per drone with
// its full gains, attitude and body. load_scenario_string(scenario_to_yaml(s), ...) equals s.
// Throws ScenarioError (from validate_scenario) if s is invalid.
std::string scenario_to_yaml(const Scenario& s);

// Semantic checks for a Scenario however it was built (file or code): throws ScenarioError with
// the key path it would have in a file (e.g. "drones[1].gains.kp") and line 0.
void validate_scenario(const Scenario& s);

}  // namespace swarmsim
