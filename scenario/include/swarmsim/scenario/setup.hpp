#pragma once
// Scenario -> what every process builds from it the same way: the formation, each agent's controller
// configuration, resting error states, virtual drones, tick timing, and which drones fly.
#include <cstdint>
#include <vector>

#include "swarmsim/core/controller_config.hpp"
#include "swarmsim/core/formation.hpp"
#include "swarmsim/core/types.hpp"
#include "swarmsim/scenario/scenario.hpp"

namespace swarmsim {

Formation formation_of(const Scenario& s);
ControllerConfig controller_config(const Scenario& s, const DroneSpec& d);

// A virtual drone's (constant-reference) state: at rho_f + R_f(t) p_r, level, moving with F.
DroneState virtual_drone_state(const Scenario& s, const DroneSpec& d, double t);

// Control ticks in the run and plant substeps per tick (validated by the scenario parser).
std::int64_t tick_count(const Scenario& s);
int substeps_per_tick(const Scenario& s);
inline double tick_s(const Scenario& s) { return 1.0 / s.control_rate_hz; }
inline double tick_time(const Scenario& s, std::int64_t k) { return static_cast<double>(k) * tick_s(s); }

// What drone j sent while it sat on the ground before t = 0 (its error state (3.81) at its start,
// t = 0): what every link carries before the run (the preroll).
ErrorState resting_error_state(const Scenario& s, std::size_t j);

// Index of drone `id` in s.drones (throws std::out_of_range naming the id).
std::size_t drone_index(const Scenario& s, DroneId id);

inline bool is_flying(const DroneSpec& d) { return d.kind == DroneKind::flying; }
// Indices into s.drones of the flying drones (the ones with an agent and a body), scenario order.
std::vector<std::size_t> flying_indices(const Scenario& s);
int flying_count(const Scenario& s);

}  // namespace swarmsim
