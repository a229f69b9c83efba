#pragma once
// The formation frame F (3.79) and the error state (3.81) of one agent against its constant
// reference p_r in F: what every process needs to know of the formation (the law, the scenario's
// resting states, virtual drones).
#include "swarmsim/core/so3.hpp"
#include "swarmsim/core/types.hpp"

namespace swarmsim {

// F: origin rho_f (W) [m], R_f(t) = R_f0 exp(S(omega_f) t) F -> W, omega_f constant in F [rad/s].
struct Formation {
  Vec3 rho_f_W = Vec3::Zero();
  Mat3 R_f0 = Mat3::Identity();
  Vec3 omega_f_F = Vec3::Zero();
  Mat3 R_f(double t) const {
    if (omega_f_F.isZero(0.0)) return R_f0;  // F fixed
    return R_f0 * exp_so3(omega_f_F * t);
  }
};

// (3.81) of drone `id` with reference p_r_F, at state x and time t.
inline ErrorState error_state_of(const Formation& F, DroneId id, const Vec3& p_r_F, const DroneState& x, double t) {
  const Mat3 R_f = F.R_f(t);
  const Vec3 rho_r = F.rho_f_W + R_f * p_r_F;      // (3.79)
  const Vec3 v_r_F = skew(F.omega_f_F) * p_r_F;    // (3.79)
  ErrorState e;
  e.id = id;
  e.p_e_F = R_f.transpose() * (rho_r - x.rho_W);  // (3.81a)
  e.v_e_F = v_r_F - R_f.transpose() * x.v_W;       // (3.81b)
  return e;
}

}  // namespace swarmsim
