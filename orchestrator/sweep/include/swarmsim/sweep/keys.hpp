#pragma once
// Sweep keys: the scenario and link fields a sweep or a margin search may vary.
#include <string>
#include <string_view>
#include <utility>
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
//   links[FROMtoTO].<link key> one directed link, FROM -> TO (drone ids): its override, made from
//                            the default link if the scenario has none
// Throws SweepError naming the key if it is unknown or names a drone id that is absent or virtual.
void apply_key(Scenario& s, std::string_view key, double value);

// Several keys: the per-link ones last, so that `delay` and `links[1to2].delay` together give link
// 1 -> 2 its own delay whatever their order.
void apply_keys(Scenario& s, const std::vector<std::pair<std::string, double>>& keys);

// Whether apply_key knows the form of `key` (its drone ids are checked only when applied).
bool is_sweep_key(std::string_view key);

// Whether `key` takes whole numbers only (send_every, links[FROMtoTO].send_every: ticks).
bool is_integer_key(std::string_view key);

// The key names for help texts (drones[ID].* written as a pattern).
std::vector<std::string> key_names();

}  // namespace swarmsim::sweep
