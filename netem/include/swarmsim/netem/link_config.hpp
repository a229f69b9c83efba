#pragma once
// Configuration of one directed link i -> j (pure data; the models live beside this file).
// PLACEHOLDER until the netem work lands: only `ideal` exists.
#include <map>
#include <string>
#include <utility>

#include "swarmsim/core/types.hpp"

namespace swarmsim::netem {

struct LinkConfig {
  std::string preset = "ideal";  // name it was built from (for results)
};

// Scenario `links:` section: a default and overrides per directed pair (from, to).
struct LinksSpec {
  LinkConfig default_link;
  std::map<std::pair<DroneId, DroneId>, LinkConfig> overrides;
  const LinkConfig& for_link(DroneId from, DroneId to) const {
    auto it = overrides.find({from, to});
    return it == overrides.end() ? default_link : it->second;
  }
};

}  // namespace swarmsim::netem
