#pragma once
// Rigid-body quadrotor (3.76) with ground contact, integrated by fixed-step RK4.
// Written with the inertial velocity v_W = R nu_B: rho' = v_W, v_W' = g e3 - (f/m) R e3, which is
// (3.76a-b) multiplied by R (R' nu + R nu' = R S(w) nu + R(-S(w) nu + g R^T e3 - f/m e3)).
// Attitude is a unit quaternion, q' = 1/2 q (x) [0, w] (4.1c), renormalised after every step.
#include "swarmsim/core/types.hpp"

namespace swarmsim::plant {

// Time derivative of DroneState (q' as a 4-vector w, x, y, z).
struct StateDot {
  Vec3 rho_dot = Vec3::Zero();
  Vec3 v_dot = Vec3::Zero();
  Eigen::Vector4d q_dot = Eigen::Vector4d::Zero();
  Vec3 w_dot = Vec3::Zero();
};

// An external force in W and torque in B held over a step (air flow, docs/MODELS.md). Absent (nullptr):
// the thesis's (3.76) exactly.
struct Disturbance {
  Vec3 force_W = Vec3::Zero();   // [N]
  Vec3 torque_B = Vec3::Zero();  // [N m]
};

// Free flight (3.76): no ground. J w' = S(J w) w + tau (3.76d), plus the disturbance if given.
StateDot free_flight_derivative(const DroneState& x, const Command& u, const BodyParams& body,
                                const Disturbance* dist = nullptr);

// The ground is the plane z = 0 (altitude 0). A drone touching it (z >= 0) whose thrust cannot lift it
// (vertical acceleration of free flight >= 0, i.e. pointing down) rests: no translation, no rotation.
bool resting_on_ground(const DroneState& x, const Command& u, const BodyParams& body);

// Derivative with the ground: zero while resting, free flight otherwise.
// A drone resting on the ground is held by it: the disturbance does not move it.
StateDot derivative(const DroneState& x, const Command& u, const BodyParams& body, const Disturbance* dist = nullptr);

// One RK4 step of length h [s] with u held. Afterwards: |q| = 1, and a drone that reached the
// ground (z > 0) is put on it with its downward velocity and its rates removed (inelastic landing).
DroneState rk4_step(const DroneState& x, const Command& u, double h, const BodyParams& body,
                    const Disturbance* dist = nullptr);

// Clamp a command to the actuator limits (thrust range, per-axis torque bound).
struct CommandLimits {
  double f_min_N, f_max_N, tau_max_Nm;
};
Command saturate(const Command& u, const CommandLimits& lim);

}  // namespace swarmsim::plant
