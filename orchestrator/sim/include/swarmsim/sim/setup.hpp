#pragma once
// Scenario -> the pieces every backend builds the same way (controllers, initial states, layout).
#include <vector>

#include "swarmsim/agent/controller.hpp"
#include "swarmsim/core/types.hpp"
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

// The plant's work for one drone over one control tick [t, t + tick): the command clamped to the
// actuator limits (if enabled), held over substeps_per_tick RK4 steps. Every backend calls this.
DroneState plant_tick(const Scenario& s, std::size_t i, const DroneState& x, const Command& u);
Command limited(const Scenario& s, const Command& u);

// What drone j sent while it sat on the ground before t = 0 (its error state at its start, t = 0),
// used to pre-roll the links.
ErrorState resting_error_state(const Scenario& s, std::size_t j);

// A frame with every drone's id and kind filled in (scenario order), states at their defaults.
struct TickFrame;
TickFrame empty_frame(const Scenario& s);

// Index of drone `id` in s.drones (throws std::out_of_range naming the id).
std::size_t drone_index(const Scenario& s, DroneId id);

}  // namespace swarmsim::sim
