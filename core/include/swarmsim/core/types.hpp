#pragma once
// Vocabulary types. Frames: W = inertial NED (z down, gravity +g e3), B = body (x fwd, z down),
// F = formation frame. Units: SI everywhere (m, m/s, rad, rad/s, N, N m, s).
#include <Eigen/Dense>
#include <cstdint>

namespace swarmsim {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;  // unit quaternion, rotation B -> W (R = q.toRotationMatrix())

using DroneId = std::int32_t;

inline constexpr double kGravity = 9.81;  // [m/s^2], along +e3 in NED
inline const Vec3 e3{0.0, 0.0, 1.0};

// Parrot Mambo (thesis 4.1).
struct BodyParams {
  double mass_kg = 0.068;
  Vec3 inertia_diag_kgm2{0.069e-3, 0.0775e-3, 0.150e-3};  // J = diag(...) in B
  double max_thrust_N = 1.3066;  // largest total thrust the motors give [N]: the Mambo's f_max (docs/MODELS.md section 3)
  Mat3 J() const { return inertia_diag_kgm2.asDiagonal(); }
};

// Rigid-body state of one drone (3.76), velocity in W (v_W = R nu_B).
struct DroneState {
  Vec3 rho_W = Vec3::Zero();    // position of the centre of mass in W [m]
  Vec3 v_W = Vec3::Zero();      // velocity in W [m/s]
  Quat q_WB = Quat::Identity(); // attitude, B -> W
  Vec3 w_B = Vec3::Zero();      // angular velocity in B [rad/s]
};

// Actuator input (3.76): total thrust f along -e3_B and moment tau in B.
struct Command {
  double f_N = 0.0;
  Vec3 tau_B = Vec3::Zero();
};

// What agent j publishes (thesis 3.4.2 closing remarks, 4.2.3): its errors in F (3.81).
struct ErrorState {
  DroneId id = 0;
  Vec3 p_e_F = Vec3::Zero();  // p_je = p_jr - p_j [m]
  Vec3 v_e_F = Vec3::Zero();  // v_je = v_jr - v_j [m/s]
};

}  // namespace swarmsim
