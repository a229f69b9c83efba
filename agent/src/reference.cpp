#include "swarmsim/agent/reference.hpp"

#include "swarmsim/agent/thrust_direction.hpp"
#include "swarmsim/core/so3.hpp"

namespace swarmsim::agent {

Reference reference_at(const Formation& F, const Vec3& p_r_F, double mass_kg, double t) {
  Reference r;
  r.R_f = F.R_f(t);
  const Mat3 S = skew(F.omega_f_F);
  const Vec3 a_F = S * S * p_r_F;  // rho_r'' = R_f S^2 p_r
  const Vec3 j_F = S * a_F;        // rho_r''' = R_f S^3 p_r
  const Vec3 s_F = S * j_F;        // rho_r'''' = R_f S^4 p_r
  r.rho_r_W = F.rho_f_W + r.R_f * p_r_F;
  r.v_r_F = S * p_r_F;
  if (F.omega_f_F.isZero(0.0)) {  // constant reference: hover, level (what the general case gives too)
    r.f_r_N = mass_kg * kGravity;
    r.f_r_dot = 0.0;
    r.R_r = Mat3::Identity();
    r.omega_r_B = Vec3::Zero();
    r.omega_r_dot_B = Vec3::Zero();
    return r;
  }
  // Reference thrust vector T_r = m (g e3 - rho_r'') in W and its derivatives.
  const Vec3 T = mass_kg * (kGravity * e3 - r.R_f * a_F);
  const Vec3 T_dot = -mass_kg * (r.R_f * j_F);
  const Vec3 T_ddot = -mass_kg * (r.R_f * s_F);
  const UnitVectorRates n = normalise_with_rates(T, T_dot, T_ddot);
  r.f_r_N = n.norm;
  r.f_r_dot = n.norm_dot;
  r.R_r = tilt_rotation(n.n);
  r.omega_r_B = tilt_rate(n.n, n.n_dot);
  r.omega_r_dot_B = tilt_rate_dot(n.n, n.n_dot, n.n_ddot);
  return r;
}

}  // namespace swarmsim::agent
