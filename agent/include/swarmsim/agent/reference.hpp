#pragma once
// Formation frame F and one agent's reference trajectory (3.78)-(3.79), all known in closed form:
// R_f(t) = R_f0 exp(S(w_f) t) with w_f constant in F; rho_f constant and p_r constant in F, or each
// plus a path (core/path.hpp: a moving centre, a drone's own trajectory).
#include "swarmsim/core/formation.hpp"
#include "swarmsim/core/types.hpp"

namespace swarmsim::agent {

using swarmsim::Formation;

// Reference of agent i at t: rho_r and its derivatives in W, thrust f_r, attitude R_r, rates w_r, w_r' (3.78).
struct Reference {
  Mat3 R_f;             // F -> W at t
  Vec3 p_r_F;           // (3.79) p_r(t) in F
  Vec3 p_r_dot_F;       // its rate in F
  Vec3 rho_r_W;         // (3.79) rho_r = rho_f + R_f p_r
  Vec3 v_r_F;           // (3.79) v_r = R_f^T rho_r' = S(w_f) p_r
  double f_r_N;         // (3.78b) f_r R_r e3 = m (g e3 - rho_r'')
  double f_r_dot;       // d f_r / dt
  Mat3 R_r;             // reference attitude B_r -> W, R_r e3 along the reference thrust (3.118)
  Vec3 omega_r_B;       // (3.78c)
  Vec3 omega_r_dot_B;   // (3.78d)
};

Reference reference_at(const Formation& F, const Vec3& p_r_F, double mass_kg, double t, const Path& path = {});

}  // namespace swarmsim::agent
