#pragma once
// Named link models (docs/NETEM.md gives each one's origin in thesis 4.2.3 and every number).
#include <string>
#include <string_view>
#include <vector>

#include "swarmsim/netem/link_config.hpp"

namespace swarmsim::netem {

// ideal, thesis-tcp, thesis-tcp-backlog, thesis-udp.
const std::vector<std::string>& preset_names();

// The preset's config with LinkConfig::preset = name; throws std::invalid_argument if unknown.
LinkConfig preset(std::string_view name);

}  // namespace swarmsim::netem
