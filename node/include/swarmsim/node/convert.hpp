#pragma once
// Bus messages <-> the plain types the libraries use (doubles copied, never recomputed).
#include <type_traits>

#include "swarmsim/bus/messages.hpp"
#include "swarmsim/bus/wall_clock.hpp"
#include "swarmsim/core/types.hpp"

namespace swarmsim::node {

inline Vec3 vec(const std::array<double, 3>& a) { return Vec3(a[0], a[1], a[2]); }
inline std::array<double, 3> arr(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

inline bus::DroneStateMsg to_msg(DroneId id, const DroneState& x, bool on_ground) {
  bus::DroneStateMsg m;
  m.id = id;
  m.rho = arr(x.rho_W);
  m.v = arr(x.v_W);
  m.q = {x.q_WB.w(), x.q_WB.x(), x.q_WB.y(), x.q_WB.z()};
  m.w = arr(x.w_B);
  m.on_ground = on_ground;
  return m;
}

inline DroneState to_state(const bus::DroneStateMsg& m) {
  DroneState x;
  x.rho_W = vec(m.rho);
  x.v_W = vec(m.v);
  x.q_WB = Quat(m.q[0], m.q[1], m.q[2], m.q[3]);
  x.w_B = vec(m.w);
  return x;
}

// Drone id's entry of a swarm state, or null.
inline const bus::DroneStateMsg* find_drone(const bus::SwarmStateMsg& m, DroneId id) {
  for (const auto& d : m.drones)
    if (d.id == id) return &d;
  return nullptr;
}

// From an ErrorState sample, or from a Command, which carries its agent's error state for the record.
template <class M>
  requires std::is_same_v<M, bus::ErrorStateMsg> || std::is_same_v<M, bus::CommandMsg>
ErrorState to_error(const M& m) {
  ErrorState e;
  e.id = m.id;
  e.p_e_F = vec(m.p_e);
  e.v_e_F = vec(m.v_e);
  return e;
}

inline Command to_command(const bus::CommandMsg& m) { return Command{m.f, vec(m.tau)}; }
inline Command to_command(const bus::ActuationMsg& m) { return Command{m.f, vec(m.tau)}; }
inline bus::ActuationMsg to_msg(DroneId id, const Command& u) {
  bus::ActuationMsg m;
  m.id = id;
  m.f = u.f_N;
  m.tau = arr(u.tau_B);
  return m;
}

// What an agent publishes at tick k (time t), stamped with the wall clock now.
inline bus::ErrorStateMsg error_msg(DroneId id, std::int64_t k, double t, const ErrorState& e) {
  bus::ErrorStateMsg m;
  m.id = id;
  m.seq = k;
  m.t_send = t;
  m.p_e = arr(e.p_e_F);
  m.v_e = arr(e.v_e_F);
  m.stamp_wall_ns = bus::wall_clock_ns();
  return m;
}
// e: the agent's own error state of tick k (3.81), which the command carries for the record.
// status: the controller's typed status as its integer value.
inline bus::CommandMsg command_msg(DroneId id, std::int64_t k, const Command& u, std::int32_t status, const ErrorState& e) {
  bus::CommandMsg m;
  m.id = id;
  m.tick = k;
  m.f = u.f_N;
  m.tau = arr(u.tau_B);
  m.status = status;
  m.p_e = arr(e.p_e_F);
  m.v_e = arr(e.v_e_F);
  m.stamp_wall_ns = bus::wall_clock_ns();
  return m;
}

}  // namespace swarmsim::node
