#pragma once
// Controller gains, one struct per loop, with the thesis defaults.
#include "swarmsim/core/types.hpp"

namespace swarmsim {

// Position gains of the N-agent law (3.132), per agent. Thesis names: in (3.90)/(3.96)
// kp = k1 (agent 1) or k3 (agent 2), kv = k2 or k4, k_avoid = k5; in (3.132) k1, k2, k3.
struct PositionGains {
  double kp = 3.0;       // [1/s^2]
  double kv = 1.0;       // [1/s]
  double k_avoid = 0.0;  // [m^4/s^2] repulsion weight
};

// Attitude gains of (3.125) as chosen in (4.14): K_w = k_w J, K_R = k_R J, k_ji = k_att.
struct AttitudeGains {
  double k_w = 30.0;                 // K_w = k_w J [N m s]
  double k_R = 70.0;                 // K_R = k_R J [N m]
  Vec3 k_att{0.9, 1.0, 1.1};         // k_1i, k_2i, k_3i (distinct, > 0)
};

// How an agent gets d/dt u_ie (for omega_d (3.119)) and d/dt omega_d (for tau (3.125)).
// agent: what one agent really has (own state, received p_je/v_je, own ticks);
// full: full-information oracle, only the inproc backend can compute it;
// none: w_d = w_d' = 0 (an ablation: what the feedforward of (3.125) is worth).
enum class Feedforward { agent, full, none };

}  // namespace swarmsim
