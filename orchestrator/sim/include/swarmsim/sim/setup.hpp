#pragma once
// Scenario -> the pieces every backend builds the same way (controllers, initial states, layout).
#include <vector>

#include "swarmsim/agent/controller.hpp"
#include "swarmsim/scenario/scenario.hpp"

namespace swarmsim::sim {

agent::Formation formation_of(const Scenario& s);
agent::ControllerConfig controller_config(const Scenario& s, const DroneSpec& d);

// A virtual drone's (constant-reference) state: at rho_f + R_f(t) p_r, level, moving with F.
DroneState virtual_drone_state(const Scenario& s, const DroneSpec& d, double t);

// Control ticks in the run and plant substeps per tick (validated by the scenario parser).
std::int64_t tick_count(const Scenario& s);
int substeps_per_tick(const Scenario& s);
inline double tick_s(const Scenario& s) { return 1.0 / s.control_rate_hz; }
inline double tick_time(const Scenario& s, std::int64_t k) { return static_cast<double>(k) * tick_s(s); }

// Index of drone `id` in s.drones (throws std::out_of_range naming the id).
std::size_t drone_index(const Scenario& s, DroneId id);

}  // namespace swarmsim::sim
