#include "swarmsim/agent/reference.hpp"

#include "swarmsim/agent/thrust_direction.hpp"
#include "swarmsim/core/so3.hpp"

namespace swarmsim::agent {

namespace {
// Reference thrust T_r = m (g e3 - rho_r'') (3.78b) in W and its two derivatives -> f_r, R_r, w_r, w_r'.
void thrust_reference(Reference& r, const Vec3& T, const Vec3& T_dot, const Vec3& T_ddot) {
  const UnitVectorRates n = normalise_with_rates(T, T_dot, T_ddot);
  r.f_r_N = n.norm;
  r.f_r_dot = n.norm_dot;
  r.R_r = tilt_rotation(n.n);
  r.omega_r_B = tilt_rate(n.n, n.n_dot);
  r.omega_r_dot_B = tilt_rate_dot(n.n, n.n_dot, n.n_ddot);
}
}  // namespace

Reference reference_at(const Formation& F, const Vec3& p_r_F, double mass_kg, double t, const Path& path) {
  Reference r;
  if (path.active() || F.centre.active()) {  // time-varying: the general kinematics (core/formation.hpp)
    const ReferenceKinematics k = reference_kinematics(F, p_r_F, path, t);
    r.R_f = k.R_f;
    r.p_r_F = k.p_r_F;
    r.p_r_dot_F = k.p_r_dot_F;
    r.rho_r_W = k.rho_W[0];
    r.v_r_F = k.v_r_F;
    thrust_reference(r, mass_kg * (kGravity * e3 - k.rho_W[2]), -mass_kg * k.rho_W[3], -mass_kg * k.rho_W[4]);
    return r;
  }
  r.R_f = F.R_f(t);
  r.p_r_F = p_r_F;
  r.p_r_dot_F = Vec3::Zero();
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
  thrust_reference(r, T, T_dot, T_ddot);
  return r;
}

}  // namespace swarmsim::agent
