#include "swarmsim/plant/dynamics.hpp"

#include <algorithm>


namespace swarmsim::plant {

namespace {

DroneState add(const DroneState& x, const StateDot& d, double h) {
  DroneState y;
  y.rho_W = x.rho_W + h * d.rho_dot;
  y.v_W = x.v_W + h * d.v_dot;
  y.q_WB = Quat(x.q_WB.w() + h * d.q_dot[0], x.q_WB.x() + h * d.q_dot[1], x.q_WB.y() + h * d.q_dot[2],
                x.q_WB.z() + h * d.q_dot[3]);
  y.w_B = x.w_B + h * d.w_dot;
  return y;
}

// R e3 of a unit quaternion: the body z axis in W.
Vec3 body_z_axis(const Quat& q) {
  return Vec3(2.0 * (q.x() * q.z() + q.w() * q.y()), 2.0 * (q.y() * q.z() - q.w() * q.x()),
              1.0 - 2.0 * (q.x() * q.x() + q.y() * q.y()));
}

}  // namespace

StateDot free_flight_derivative(const DroneState& x, const Command& u, const BodyParams& body, const Disturbance* dist) {
  const Quat q = x.q_WB.normalized();
  const Vec3& J = body.inertia_diag_kgm2;  // J is diagonal in B
  StateDot d;
  d.rho_dot = x.v_W;                                                     // (3.76a), W form
  d.v_dot = kGravity * e3 - (u.f_N / body.mass_kg) * body_z_axis(q);     // (3.76b), W form
  const Vec3& w = x.w_B;                                                  // (4.1c): q' = 1/2 q (x) [0 w]
  d.q_dot[0] = -0.5 * (q.x() * w.x() + q.y() * w.y() + q.z() * w.z());
  d.q_dot[1] = 0.5 * (q.w() * w.x() + q.y() * w.z() - q.z() * w.y());
  d.q_dot[2] = 0.5 * (q.w() * w.y() + q.z() * w.x() - q.x() * w.z());
  d.q_dot[3] = 0.5 * (q.w() * w.z() + q.x() * w.y() - q.y() * w.x());
  d.w_dot = (J.cwiseProduct(w).cross(w) + u.tau_B).cwiseQuotient(J);    // (3.76d): S(J w) w = (J w) x w
  if (dist) {  // air flow: a force in W, a torque in B
    d.v_dot += dist->force_W / body.mass_kg;
    d.w_dot += dist->torque_B.cwiseQuotient(J);
  }
  return d;
}

bool resting_on_ground(const DroneState& x, const Command& u, const BodyParams& body) {
  if (x.rho_W.z() < 0.0) return false;
  const double a_z = kGravity - (u.f_N / body.mass_kg) * body_z_axis(x.q_WB.normalized()).z();
  return a_z >= 0.0 && x.v_W.z() >= 0.0;
}

StateDot derivative(const DroneState& x, const Command& u, const BodyParams& body, const Disturbance* dist) {
  if (resting_on_ground(x, u, body)) return StateDot{};
  return free_flight_derivative(x, u, body, dist);
}

DroneState rk4_step(const DroneState& x, const Command& u, double h, const BodyParams& body, const Disturbance* dist) {
  const StateDot k1 = derivative(x, u, body, dist);
  const StateDot k2 = derivative(add(x, k1, 0.5 * h), u, body, dist);
  const StateDot k3 = derivative(add(x, k2, 0.5 * h), u, body, dist);
  const StateDot k4 = derivative(add(x, k3, h), u, body, dist);
  StateDot k;
  k.rho_dot = (k1.rho_dot + 2.0 * k2.rho_dot + 2.0 * k3.rho_dot + k4.rho_dot) / 6.0;
  k.v_dot = (k1.v_dot + 2.0 * k2.v_dot + 2.0 * k3.v_dot + k4.v_dot) / 6.0;
  k.q_dot = (k1.q_dot + 2.0 * k2.q_dot + 2.0 * k3.q_dot + k4.q_dot) / 6.0;
  k.w_dot = (k1.w_dot + 2.0 * k2.w_dot + 2.0 * k3.w_dot + k4.w_dot) / 6.0;
  DroneState y = add(x, k, h);
  y.q_WB.normalize();
  if (y.rho_W.z() > 0.0) {  // reached the ground during the step: inelastic landing
    y.rho_W.z() = 0.0;
    y.v_W = Vec3::Zero();
    y.w_B = Vec3::Zero();
  } else if (resting_on_ground(y, u, body)) {
    y.v_W = Vec3::Zero();
    y.w_B = Vec3::Zero();
  }
  return y;
}

Command saturate(const Command& u, const CommandLimits& lim) {
  Command s;
  s.f_N = std::clamp(u.f_N, lim.f_min_N, lim.f_max_N);
  s.tau_B = u.tau_B.cwiseMax(-lim.tau_max_Nm).cwiseMin(lim.tau_max_Nm);
  return s;
}

}  // namespace swarmsim::plant
