#pragma once
// Overrides of scenario keys by their path in the file (`swarm run --set seed=7`,
// `--set links.default={preset: thesis-udp}`, `--set drones[0].start.position=[0, 0, -1]`): set in
// the parsed document before it is read, so every rule of the file holds for them, for every key
// the parser knows, including keys added later.
#include <string>
#include <vector>

#include "swarmsim/scenario/scenario.hpp"
#include "swarmsim/scenario/yaml_reader.hpp"

namespace swarmsim {

struct PathOverride {
  std::string path;   // key path as in error messages: name, a.b, drones[1].gains.kp (list index, from 0)
  std::string value;  // YAML text: 7, ideal, [0, 0, -1], {preset: thesis-udp, delay: 0.2}
};

// Sets every path in `doc`, in order, creating missing maps on the way. Throws ScenarioError (file
// "--set", the path as key) for a malformed path or value, a path through a value that is not a map
// or a list, or a list index past its end.
void apply_path_overrides(YAML::Node& doc, const std::vector<PathOverride>& overrides);

// load_scenario_file() of `path` with the overrides applied to its document first. A value an
// override sets has no line in the file: its errors name the key with line 0.
Scenario load_scenario_file(const std::string& path, const std::vector<PathOverride>& overrides);

}  // namespace swarmsim
