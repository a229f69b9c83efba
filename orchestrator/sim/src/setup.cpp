#include "swarmsim/sim/setup.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "swarmsim/core/so3.hpp"
#include "swarmsim/plant/dynamics.hpp"
#include "swarmsim/sim/frame.hpp"

namespace swarmsim::sim {

agent::Formation formation_of(const Scenario& s) {
  agent::Formation F;
  F.rho_f_W = s.formation.rho_f_W;
  F.R_f0 = s.formation.q_f0.normalized().toRotationMatrix();
  F.omega_f_F = s.formation.omega_f_F;
  return F;
}

agent::ControllerConfig controller_config(const Scenario& s, const DroneSpec& d) {
  agent::ControllerConfig c;
  c.id = d.id;
  c.p_r_F = d.p_r_F;
  c.gains = d.gains;
  c.attitude = d.attitude;
  c.body = d.body;
  c.formation = formation_of(s);
  c.tick_s = tick_s(s);
  c.feedforward = s.feedforward;
  return c;
}

DroneState virtual_drone_state(const Scenario& s, const DroneSpec& d, double t) {
  const agent::Formation F = formation_of(s);
  const Mat3 R_f = F.R_f(t);
  DroneState x;
  x.rho_W = F.rho_f_W + R_f * d.p_r_F;
  x.v_W = R_f * (skew(F.omega_f_F) * d.p_r_F);
  return x;
}

std::int64_t tick_count(const Scenario& s) {
  return static_cast<std::int64_t>(std::llround(s.duration_s * s.control_rate_hz));
}

int substeps_per_tick(const Scenario& s) {
  return static_cast<int>(std::lround(s.plant_rate_hz / s.control_rate_hz));
}

Command limited(const Scenario& s, const Command& u) {
  if (!s.limits.enabled) return u;
  return plant::saturate(u, plant::CommandLimits{s.limits.f_min_N, s.limits.f_max_N, s.limits.tau_max_Nm});
}

DroneState plant_tick(const Scenario& s, std::size_t i, const DroneState& x, const Command& u) {
  const int n = substeps_per_tick(s);
  const double h = tick_s(s) / n;
  DroneState y = x;
  for (int m = 0; m < n; ++m) y = plant::rk4_step(y, u, h, s.drones[i].body);
  return y;
}

ErrorState resting_error_state(const Scenario& s, std::size_t j) {
  return agent::Controller(controller_config(s, s.drones[j])).error_state(s.drones[j].initial, 0.0);
}

TickFrame empty_frame(const Scenario& s) {
  TickFrame f;
  for (const DroneSpec& d : s.drones) {
    DroneTick t;
    t.id = d.id;
    t.is_virtual = d.kind == DroneKind::virtual_drone;
    t.e.id = d.id;
    f.drones.push_back(t);
  }
  return f;
}

std::size_t drone_index(const Scenario& s, DroneId id) {
  for (std::size_t i = 0; i < s.drones.size(); ++i)
    if (s.drones[i].id == id) return i;
  throw std::out_of_range("drone id " + std::to_string(id) + " is not in scenario '" + s.name + "'");
}

}  // namespace swarmsim::sim
