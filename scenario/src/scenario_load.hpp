#pragma once
// The loaders of load.hpp with a hook on the parsed document (overrides.hpp sets keys through it).
#include <functional>
#include <string>

#include "swarmsim/scenario/scenario.hpp"
#include "swarmsim/scenario/yaml_reader.hpp"

namespace swarmsim::detail {

// Called on the document after YAML parsing and the duplicate-key check, before it is read.
using DocumentEdit = std::function<void(YAML::Node&)>;

Scenario load_scenario_string(const std::string& yaml, const std::string& name_for_errors, const DocumentEdit& edit);
Scenario load_scenario_file(const std::string& path, const DocumentEdit& edit);

}  // namespace swarmsim::detail
