#pragma once
// Attitude tracking errors (3.121) and the torque (3.125) that makes their dynamics (3.126).
#include "swarmsim/core/gains.hpp"
#include "swarmsim/core/types.hpp"

namespace swarmsim::agent {

// What the attitude loop tracks: the reference attitude and, relative to it, the desired tilt.
struct AttitudeTarget {
  Mat3 R_r = Mat3::Identity();        // reference attitude B_r -> W
  Vec3 omega_r = Vec3::Zero();        // [rad/s] in B_r
  Vec3 omega_r_dot = Vec3::Zero();    // [rad/s^2]
  Mat3 R_d = Mat3::Identity();        // (3.118), relative to R_r: R -> R_r R_d
  Vec3 omega_d = Vec3::Zero();        // (3.119) [rad/s]
  Vec3 omega_d_dot = Vec3::Zero();    // [rad/s^2]
};

struct AttitudeErrors {
  Mat3 R_tilde;      // (3.121) R~ = R_d^T R_r^T R
  Vec3 omega_tilde;  // (3.121) w~ = w - R^T R_r w_r - R~^T w_d [rad/s]
};

AttitudeErrors attitude_errors(const Mat3& R, const Vec3& omega_B, const AttitudeTarget& target);

// (3.125) with K_w = k_w J, K_R = k_R J (4.14).
Vec3 attitude_torque(const Mat3& R, const Vec3& omega_B, const AttitudeTarget& target,
                     const AttitudeGains& gains, const Mat3& J);

}  // namespace swarmsim::agent
