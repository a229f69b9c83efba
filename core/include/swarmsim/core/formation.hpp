#pragma once
// The formation frame F (3.79) and the error state (3.81) of one agent against its constant
// reference p_r in F: what every process needs to know of the formation (the law, the scenario's
// resting states, virtual drones).
#include "swarmsim/core/path.hpp"
#include "swarmsim/core/so3.hpp"
#include "swarmsim/core/types.hpp"

namespace swarmsim {

// F: origin rho_f (W) [m] (plus the offset path `centre`, in W: a moving formation centre),
// R_f(t) = R_f0 exp(S(omega_f) t) F -> W, omega_f constant in F [rad/s].
struct Formation {
  Vec3 rho_f_W = Vec3::Zero();
  Path centre;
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

// A time-varying reference p_r(t) = p_r + path(t) in F on a formation with a moving centre
// rho_f(t) = rho_f + centre(t) (3.79): rho_r = rho_f(t) + R_f(t) p_r(t) and its first four time
// derivatives in W, with R_f' = R_f S(w_f) (w_f constant): d^n/dt^n (R_f p) = R_f (S + d/dt)^n p.
struct ReferenceKinematics {
  Mat3 R_f;
  Vec3 rho_W[5];   // rho_r and its derivatives 1..4 in W [m, m/s, m/s^2, m/s^3, m/s^4]
  Vec3 p_r_F;      // p_r(t) in F [m]
  Vec3 p_r_dot_F;  // its rate in F [m/s]
  Vec3 v_r_F;      // (3.79) v_r = R_f^T rho_r' [m/s]
};

inline ReferenceKinematics reference_kinematics(const Formation& F, const Vec3& p_r_F, const Path& path, double t) {
  ReferenceKinematics k;
  k.R_f = F.R_f(t);
  const Mat3 S = skew(F.omega_f_F);
  const PathPoint P = path.at(t), C = F.centre.at(t);
  const Vec3 p = p_r_F + P.d[0];
  const Vec3 Sp = S * p, S2p = S * Sp, S3p = S * S2p, S4p = S * S3p;
  const Vec3 Sp1 = S * P.d[1], S2p1 = S * Sp1, S3p1 = S * S2p1;
  const Vec3 Sp2 = S * P.d[2], S2p2 = S * Sp2, Sp3 = S * P.d[3];
  const Vec3 D[5] = {p, Sp + P.d[1], S2p + 2.0 * Sp1 + P.d[2], S3p + 3.0 * S2p1 + 3.0 * Sp2 + P.d[3],
                     S4p + 4.0 * S3p1 + 6.0 * S2p2 + 4.0 * Sp3 + P.d[4]};
  k.rho_W[0] = F.rho_f_W + C.d[0] + k.R_f * D[0];
  for (int n = 1; n < 5; ++n) k.rho_W[n] = C.d[n] + k.R_f * D[n];
  k.p_r_F = p;
  k.p_r_dot_F = P.d[1];
  k.v_r_F = k.R_f.transpose() * C.d[1] + D[1];
  return k;
}

// (3.81) against a time-varying reference (the function above when neither path is active).
inline ErrorState error_state_of(const Formation& F, DroneId id, const Vec3& p_r_F, const Path& path,
                                 const DroneState& x, double t) {
  if (!path.active() && !F.centre.active()) return error_state_of(F, id, p_r_F, x, t);
  const ReferenceKinematics k = reference_kinematics(F, p_r_F, path, t);
  ErrorState e;
  e.id = id;
  e.p_e_F = k.R_f.transpose() * (k.rho_W[0] - x.rho_W);  // (3.81a)
  e.v_e_F = k.v_r_F - k.R_f.transpose() * x.v_W;         // (3.81b)
  return e;
}

}  // namespace swarmsim
