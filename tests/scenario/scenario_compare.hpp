#pragma once
// Field-by-field equality of two Scenarios for the round-trip tests (source_file excepted).
#include <catch2/catch.hpp>

#include "swarmsim/scenario/scenario.hpp"

// Attitudes are written as roll, pitch, yaw and read back: each of the few trig and arithmetic
// operations on the way costs at most a few ulp (1.1e-16), so 1e-13 rad bounds the change with a
// wide margin while catching any wrong convention (errors of order 1).
inline void require_same_rotation(const swarmsim::Quat& a, const swarmsim::Quat& b) {
  CHECK(a.angularDistance(b) < 1e-13);
}

inline void require_equal(const swarmsim::Scenario& a, const swarmsim::Scenario& b) {
  using swarmsim::DroneKind;
  CHECK(a.name == b.name);
  CHECK(a.duration_s == b.duration_s);
  CHECK(a.control_rate_hz == b.control_rate_hz);
  CHECK(a.plant_rate_hz == b.plant_rate_hz);
  CHECK(a.collision_radius_m == b.collision_radius_m);
  CHECK(a.seed == b.seed);
  CHECK(a.feedforward == b.feedforward);
  CHECK(a.limits.enabled == b.limits.enabled);
  if (a.limits.enabled) {
    CHECK(a.limits.f_min_N == b.limits.f_min_N);
    CHECK(a.limits.f_max_N == b.limits.f_max_N);
    CHECK(a.limits.tau_max_Nm == b.limits.tau_max_Nm);
  }
  CHECK(a.saturation.enabled == b.saturation.enabled);
  CHECK(a.saturation.f_min_N == b.saturation.f_min_N);
  CHECK(a.saturation.f_max_N == b.saturation.f_max_N);
  CHECK(a.saturation.tilt_max_rad == b.saturation.tilt_max_rad);
  CHECK(a.personal_space == b.personal_space);
  CHECK(a.takeoff.enabled == b.takeoff.enabled);
  CHECK(a.takeoff.hold_s == b.takeoff.hold_s);
  CHECK(a.motors.enabled == b.motors.enabled);
  CHECK(a.motors.time_constant_s == b.motors.time_constant_s);
  CHECK(a.gusts.enabled == b.gusts.enabled);
  CHECK(a.gusts.force_sigma_N == b.gusts.force_sigma_N);
  CHECK(a.gusts.torque_sigma_Nm == b.gusts.torque_sigma_Nm);
  CHECK(a.gusts.correlation_time_s == b.gusts.correlation_time_s);
  CHECK(a.faults.lease_s == b.faults.lease_s);
  CHECK(a.faults.command_hold_s == b.faults.command_hold_s);
  CHECK(a.model.plant == b.model.plant);
  CHECK(a.model.law == b.model.law);
  CHECK(a.model.dim == b.model.dim);
  CHECK(a.model.reference_velocity_F == b.model.reference_velocity_F);
  CHECK(a.model.reference_frequency_hz == b.model.reference_frequency_hz);
  CHECK(a.formation.rho_f_W == b.formation.rho_f_W);
  require_same_rotation(a.formation.q_f0, b.formation.q_f0);
  CHECK(a.formation.omega_f_F == b.formation.omega_f_F);
  REQUIRE(a.drones.size() == b.drones.size());
  for (std::size_t i = 0; i < a.drones.size(); ++i) {
    INFO("drones[" << i << "]");
    const auto& x = a.drones[i];
    const auto& y = b.drones[i];
    CHECK(x.id == y.id);
    CHECK(x.kind == y.kind);
    CHECK(x.p_r_F == y.p_r_F);
    if (x.kind == DroneKind::flying) {  // a virtual drone's initial state is not part of the scenario
      CHECK(x.initial.rho_W == y.initial.rho_W);
      CHECK(x.initial.v_W == y.initial.v_W);
      require_same_rotation(x.initial.q_WB, y.initial.q_WB);
      CHECK(x.initial.w_B == y.initial.w_B);
    }
    CHECK(x.gains.kp == y.gains.kp);
    CHECK(x.gains.kv == y.gains.kv);
    CHECK(x.gains.k_avoid == y.gains.k_avoid);
    CHECK(x.attitude.k_w == y.attitude.k_w);
    CHECK(x.attitude.k_R == y.attitude.k_R);
    CHECK(x.attitude.k_att == y.attitude.k_att);
    CHECK(x.body.mass_kg == y.body.mass_kg);
    CHECK(x.body.inertia_diag_kgm2 == y.body.inertia_diag_kgm2);
    CHECK(x.wave.amplitude_F == y.wave.amplitude_F);
    CHECK(x.wave.phase_rad == y.wave.phase_rad);
  }
  CHECK(a.links.default_link == b.links.default_link);
  CHECK(a.links.overrides == b.links.overrides);
  CHECK(a.expect == b.expect);
}
