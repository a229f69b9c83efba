#pragma once
// The scenario's `agents:` section (docs/SCENARIO.md) <-> AgentsSpec, strict like the rest of the file.
#include <ostream>
#include <string>

#include <vector>

#include "swarmsim/core/agent_model.hpp"
#include "swarmsim/scenario/scenario.hpp"
#include "swarmsim/scenario/yaml_reader.hpp"

namespace swarmsim {

// `agents` is the reader of the `agents:` map; `drones` the scenario's (an override names a flying one).
// Throws ScenarioError naming file, line and key.
AgentsSpec parse_agents(YamlMap agents, const std::vector<DroneSpec>& drones);

// Writes `agents:` with every field explicit (nothing when the spec is all default, so scenarios
// without the section are written as before).
void write_agents(std::ostream& os, const AgentsSpec& spec);

// A `path:` map (a drone's, in F, or the formation centre's, in W): {waypoints: [{t, p}, ...]} or
// {circle: {centre, radius, rate, phase}}. Throws ScenarioError naming file, line and key.
Path parse_path(YamlMap path);
// The same as one flow-style YAML map (what parse_path reads back equal).
std::string path_yaml(const Path& p);

}  // namespace swarmsim
