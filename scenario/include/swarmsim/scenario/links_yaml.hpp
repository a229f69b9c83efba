#pragma once
// The scenario's `links:` section -> netem::LinksSpec (strict, like the rest of the file).
#include "swarmsim/netem/link_config.hpp"
#include "swarmsim/scenario/yaml_reader.hpp"

namespace swarmsim {

// `links` is the reader of the `links:` map. Throws ScenarioError naming file, line and key.
netem::LinksSpec parse_links(YamlMap links);

}  // namespace swarmsim
