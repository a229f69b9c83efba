#pragma once
// Sweep keys: the scenario and link fields a sweep or a margin search may vary.
#include <string>
#include <string_view>
#include <vector>

#include "swarmsim/scenario/scenario.hpp"

namespace swarmsim::sweep {

// Sets `key` = value in `s` (does not validate):
//   kp, kv, k_avoid          the gain of every flying drone (3.132)
//   drones[ID].kp|kv|k_avoid the gain of the flying drone whose id is ID (an id, not a list index)
//   duration                 the run's simulated time [s]
//   collision_radius         [m]
//   every netem::sweep_keys() key (delay, loss, jitter.sigma, ...): the default link and every
//                            override (netem::set_field)
// Throws SweepError naming the key if it is unknown or names a drone id that is absent or virtual.
void apply_key(Scenario& s, std::string_view key, double value);

// The key names for help texts (drones[ID].* written as a pattern).
std::vector<std::string> key_names();

}  // namespace swarmsim::sweep
