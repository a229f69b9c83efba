#include "swarmsim/node/edge.hpp"

#include <cmath>

namespace swarmsim::node {

namespace {
template <std::size_t N>
bool finite(const std::array<double, N>& a) {
  for (double v : a)
    if (!std::isfinite(v)) return false;
  return true;
}
bool unit(const std::array<double, 4>& q) {
  return std::abs(std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]) - 1.0) <= kUnitQuatTolerance;
}
}  // namespace

const char* to_string(Reject r) {
  switch (r) {
    case Reject::non_finite: return "non_finite";
    case Reject::unknown_id: return "unknown_id";
    case Reject::absurd: return "absurd";
    case Reject::stale: return "stale";
    case Reject::future: return "future";
  }
  return "?";
}

bool Edge::reject(Reject r) {
  ++counts_[static_cast<std::size_t>(r)];
  return false;
}

bool Edge::flying(std::int32_t id) const {
  for (const DroneSpec& d : s_.drones)
    if (d.id == id) return d.kind == DroneKind::flying;
  return false;
}

bool Edge::within_limits(const bus::ActuationMsg& a) const {
  const ActuatorLimits& l = s_.limits;
  if (!l.enabled || (a.f == 0.0 && a.tau == std::array<double, 3>{})) return true;
  if (a.f < l.f_min_N || a.f > l.f_max_N) return false;
  for (double t : a.tau)
    if (std::abs(t) > l.tau_max_Nm) return false;
  return true;
}

bool Edge::tick_ok(std::int64_t tick, std::int64_t k, std::int64_t ahead) {
  if (tick < k) return reject(Reject::stale);
  if (tick > k + ahead) return reject(Reject::future);
  return true;
}

// A state or an error state may be non-finite: the physics of a run that diverged, data as in the in-process
// run (recorded, and flagged by the sanity monitor). Times, thrust and torque are never, from a correct node.
bool Edge::pass(const bus::ErrorStateMsg& m, std::int64_t k, std::int64_t ahead) {
  if (!std::isfinite(m.t_send)) return reject(Reject::non_finite);
  if (!flying(m.id)) return reject(Reject::unknown_id);
  if (!at_tick(m.t_send, m.seq)) return reject(Reject::absurd);  // an agent sends tick_time(seq)
  return tick_ok(m.seq, k, ahead);
}

bool Edge::pass(const bus::CommandMsg& m, std::int64_t k, std::int64_t ahead) {
  if (!std::isfinite(m.f) || !finite(m.tau)) return reject(Reject::non_finite);  // the safe output is finite
  if (!flying(m.id)) return reject(Reject::unknown_id);
  if (m.status < 0 || m.status >= kCommandStatusCount) return reject(Reject::absurd);  // no controller status
  return tick_ok(m.tick, k, ahead);
}

bool Edge::pass_drones(const std::vector<bus::DroneStateMsg>& drones) {
  for (const auto& d : drones) {
    if (!flying(d.id)) return reject(Reject::unknown_id);
    if (finite(d.q) && !unit(d.q)) return reject(Reject::absurd);  // a non-finite q_WB: a diverged state
  }
  return true;
}

bool Edge::pass(const bus::SwarmStateMsg& m, std::int64_t k, std::int64_t ahead) {
  if (!std::isfinite(m.t)) return reject(Reject::non_finite);
  if (!pass_drones(m.drones)) return false;
  if (!at_tick(m.t, m.tick)) return reject(Reject::absurd);
  return tick_ok(m.tick, k, ahead);
}

bool Edge::pass(const bus::TickRecordMsg& m, std::int64_t k, std::int64_t ahead) {
  if (!std::isfinite(m.t)) return reject(Reject::non_finite);
  if (!pass_drones(m.drones)) return false;
  for (const auto& c : m.commands)
    if (!pass(c, m.tick)) return false;
  for (const auto& a : m.applied) {
    if (!std::isfinite(a.f) || !finite(a.tau)) return reject(Reject::non_finite);
    if (!flying(a.id)) return reject(Reject::unknown_id);
    if (!within_limits(a)) return reject(Reject::absurd);
  }
  if (!at_tick(m.t, m.tick)) return reject(Reject::absurd);
  return tick_ok(m.tick, k, ahead);
}

bool Edge::pass(const bus::ClockMsg& m, std::int64_t k) {
  if (!std::isfinite(m.t)) return reject(Reject::non_finite);
  if (m.tick < -1 || !at_tick(m.t, m.tick)) return reject(Reject::absurd);
  if (m.tick > k) return reject(Reject::future);
  return true;
}

std::uint64_t Edge::total() const {
  std::uint64_t n = 0;
  for (auto c : counts_) n += c;
  return n;
}

}  // namespace swarmsim::node
