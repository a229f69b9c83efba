#include "swarmsim/agent/attitude_law.hpp"

#include "swarmsim/core/so3.hpp"

namespace swarmsim::agent {

AttitudeErrors attitude_errors(const Mat3& R, const Vec3& w, const AttitudeTarget& t) {
  AttitudeErrors e;
  e.R_tilde = t.R_d.transpose() * t.R_r.transpose() * R;                                   // (3.121)
  e.omega_tilde = w - R.transpose() * t.R_r * t.omega_r - e.R_tilde.transpose() * t.omega_d;  // (3.121)
  return e;
}

Vec3 attitude_torque(const Mat3& R, const Vec3& w, const AttitudeTarget& t, const AttitudeGains& g,
                     const Mat3& J) {
  const AttitudeErrors e = attitude_errors(R, w, t);
  const Mat3& Rt = e.R_tilde;
  const Vec3& wt = e.omega_tilde;
  Vec3 restoring = Vec3::Zero();  // sum_j k_ji (e_j x R~^T e_j)
  for (int j = 0; j < 3; ++j) {
    const Vec3 ej = Vec3::Unit(j);
    restoring += g.k_att[j] * ej.cross(Rt.transpose() * ej);
  }
  return -skew(J * w) * w + J * R.transpose() * t.R_r * t.omega_r_dot              // (3.125)
         - J * skew(wt) * (w - wt)
         - J * Rt.transpose() * (skew(t.omega_d) * t.R_d.transpose() * t.omega_r - t.omega_d_dot)
         - g.k_w * J * wt + g.k_R * J * restoring;
}

}  // namespace swarmsim::agent
