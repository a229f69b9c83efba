#pragma once
// A scenario as run: everything in SI units, positions NED (z down; altitude h is z = -h).
#include <cstdint>
#include <string>
#include <vector>

#include "swarmsim/core/types.hpp"
#include "swarmsim/netem/link_config.hpp"

namespace swarmsim {

enum class DroneKind { flying, virtual_drone };  // a virtual drone sits at its reference forever

// Position gains of the N-agent law (3.132), per agent. Thesis names: in (3.90)/(3.96)
// kp = k1 (agent 1) or k3 (agent 2), kv = k2 or k4, k_avoid = k5; in (3.132) k1, k2, k3.
struct PositionGains {
  double kp = 3.0;       // [1/s^2]
  double kv = 1.0;       // [1/s]
  double k_avoid = 0.0;  // [m^5/s^2] repulsion weight
};

// Attitude gains of (3.125) as chosen in (4.14): K_w = k_w J, K_R = k_R J, k_ji = k_att.
struct AttitudeGains {
  double k_w = 30.0;                 // K_w = k_w J [N m s]
  double k_R = 70.0;                 // K_R = k_R J [N m]
  Vec3 k_att{0.9, 1.0, 1.1};         // k_1i, k_2i, k_3i (distinct, > 0)
};

struct DroneSpec {
  DroneId id = 0;
  DroneKind kind = DroneKind::flying;
  Vec3 p_r_F = Vec3::Zero();   // reference position in F (3.79) [m]
  DroneState initial;          // state at t = 0 (W); for a virtual drone: ignored (sits at ref)
  PositionGains gains;
  AttitudeGains attitude;
  BodyParams body;
};

// Formation frame F (3.79): rho_f and R_f(t) = R_f0 exp(S(omega_f) t), omega_f constant in F.
struct FormationFrame {
  Vec3 rho_f_W = Vec3::Zero();   // [m]
  Quat q_f0 = Quat::Identity();  // R_f at t = 0
  Vec3 omega_f_F = Vec3::Zero(); // [rad/s]
};

// How an agent gets d/dt u_ie (for omega_d (3.119)) and d/dt omega_d (for tau (3.125)).
// agent: what one agent really has (own state, received p_je/v_je, own ticks);
// full: full-information oracle, only the inproc backend can compute it.
enum class Feedforward { agent, full };

// Optional actuator limits; off by default so the thesis's unsaturated law is what runs.
struct ActuatorLimits {
  bool enabled = false;
  double f_min_N = 0.0;
  double f_max_N = 0.0;
  double tau_max_Nm = 0.0;  // per axis
};

struct Scenario {
  std::string name;
  std::string source_file;          // where it was read from ("" if built in code)
  double duration_s = 30.0;
  double control_rate_hz = 200.0;   // agents' tick (thesis: 200 Hz)
  double plant_rate_hz = 1000.0;    // RK4 substeps; must be an integer multiple of control rate
  double collision_radius_m = 0.09; // Mambo body 0.18 x 0.18 m: collision if d_ij < 2 r
  std::uint64_t seed = 1;
  Feedforward feedforward = Feedforward::agent;
  ActuatorLimits limits;
  FormationFrame formation;
  std::vector<DroneSpec> drones;
  netem::LinksSpec links;
};

}  // namespace swarmsim
