#pragma once
// Plain message <-> fastddsgen type, field by field. from_wire returns false for an enum value the plain
// type does not define (the reader then drops the sample).
#include <vector>

#include "../topics.hpp"
#include "swarm_idl_fast/swarmPubSubTypes.h"

namespace swarmsim::bus::detail::fast {

template <class T>
struct Wire;
template <> struct Wire<ErrorStateMsg> { using type = swarm::ErrorState; using pubsub = swarm::ErrorStatePubSubType; };
template <> struct Wire<SwarmStateMsg> { using type = swarm::SwarmState; using pubsub = swarm::SwarmStatePubSubType; };
template <> struct Wire<TickRecordMsg> { using type = swarm::TickRecord; using pubsub = swarm::TickRecordPubSubType; };
template <> struct Wire<CommandMsg> { using type = swarm::Command; using pubsub = swarm::CommandPubSubType; };
template <> struct Wire<ClockMsg> { using type = swarm::Clock; using pubsub = swarm::ClockPubSubType; };
template <> struct Wire<RunControlMsg> { using type = swarm::RunControl; using pubsub = swarm::RunControlPubSubType; };
template <> struct Wire<StatusMsg> { using type = swarm::Status; using pubsub = swarm::StatusPubSubType; };

inline void to_wire(const ErrorStateMsg& m, swarm::ErrorState& w) {
  w.id(m.id);
  w.seq(m.seq);
  w.t_send(m.t_send);
  w.stamp_wall_ns(m.stamp_wall_ns);
  w.p_e(m.p_e);
  w.v_e(m.v_e);
}
inline bool from_wire(const swarm::ErrorState& w, ErrorStateMsg& m) {
  m.id = w.id();
  m.seq = w.seq();
  m.t_send = w.t_send();
  m.stamp_wall_ns = w.stamp_wall_ns();
  m.p_e = w.p_e();
  m.v_e = w.v_e();
  return true;
}

inline void to_wire(const DroneStateMsg& m, swarm::DroneState& w) {
  w.id(m.id);
  w.rho(m.rho);
  w.v(m.v);
  w.q(m.q);
  w.w(m.w);
  w.on_ground(m.on_ground);
}
inline void from_wire(const swarm::DroneState& w, DroneStateMsg& m) {
  m.id = w.id();
  m.rho = w.rho();
  m.v = w.v();
  m.q = w.q();
  m.w = w.w();
  m.on_ground = w.on_ground();
}

inline void to_wire(const CommandMsg& m, swarm::Command& w) {
  w.id(m.id);
  w.tick(m.tick);
  w.f(m.f);
  w.tau(m.tau);
  w.status(m.status);
  w.stamp_wall_ns(m.stamp_wall_ns);
  w.p_e(m.p_e);
  w.v_e(m.v_e);
}
inline bool from_wire(const swarm::Command& w, CommandMsg& m) {
  m.id = w.id();
  m.tick = w.tick();
  m.f = w.f();
  m.tau = w.tau();
  m.status = w.status();
  m.stamp_wall_ns = w.stamp_wall_ns();
  m.p_e = w.p_e();
  m.v_e = w.v_e();
  return true;
}

inline void to_wire(const ActuationMsg& m, swarm::Actuation& w) {
  w.id(m.id);
  w.f(m.f);
  w.tau(m.tau);
}
inline void from_wire(const swarm::Actuation& w, ActuationMsg& m) {
  m.id = w.id();
  m.f = w.f();
  m.tau = w.tau();
}

// A fastddsgen sequence from plain structs, and back.
template <class W, class P>
void to_sequence(const std::vector<P>& plain, std::vector<W>& seq) {
  seq.resize(plain.size());
  for (std::size_t i = 0; i < plain.size(); ++i) to_wire(plain[i], seq[i]);
}
template <class W, class P>
void from_sequence(const std::vector<W>& seq, std::vector<P>& plain) {
  plain.resize(seq.size());
  for (std::size_t i = 0; i < plain.size(); ++i) from_wire(seq[i], plain[i]);
}

inline void to_wire(const SwarmStateMsg& m, swarm::SwarmState& w) {
  w.tick(m.tick);
  w.t(m.t);
  to_sequence(m.drones, w.drones());
}
inline bool from_wire(const swarm::SwarmState& w, SwarmStateMsg& m) {
  m.tick = w.tick();
  m.t = w.t();
  from_sequence(w.drones(), m.drones);
  return true;
}

inline void to_wire(const TickRecordMsg& m, swarm::TickRecord& w) {
  w.tick(m.tick);
  w.t(m.t);
  to_sequence(m.drones, w.drones());
  to_sequence(m.commands, w.commands());
  to_sequence(m.applied, w.applied());
}
inline bool from_wire(const swarm::TickRecord& w, TickRecordMsg& m) {
  m.tick = w.tick();
  m.t = w.t();
  from_sequence(w.drones(), m.drones);
  from_sequence(w.commands(), m.commands);
  from_sequence(w.applied(), m.applied);
  return true;
}

inline void to_wire(const ClockMsg& m, swarm::Clock& w) {
  w.tick(m.tick);
  w.t(m.t);
}
inline bool from_wire(const swarm::Clock& w, ClockMsg& m) {
  m.tick = w.tick();
  m.t = w.t();
  return true;
}

inline void to_wire(const RunControlMsg& m, swarm::RunControl& w) {
  w.run_id(m.run_id);
  w.run_command(static_cast<swarm::RunCommand>(m.command));
  w.time_mode(static_cast<swarm::TimeMode>(m.time_mode));
  w.t0_wall_ns(m.t0_wall_ns);
  w.duration_s(m.duration_s);
  w.n_drones(m.n_drones);
  w.seed(m.seed);
}
inline bool from_wire(const swarm::RunControl& w, RunControlMsg& m) {
  m.run_id = w.run_id();
  m.t0_wall_ns = w.t0_wall_ns();
  m.duration_s = w.duration_s();
  m.n_drones = w.n_drones();
  m.seed = w.seed();
  return enum_from_wire(w.run_command(), RunCommand::stop, m.command) &&
         enum_from_wire(w.time_mode(), TimeMode::realtime, m.time_mode);
}

inline void to_wire(const StatusMsg& m, swarm::Status& w) {
  w.kind(static_cast<swarm::ProcessKind>(m.kind));
  w.id(m.id);
  w.run_id(m.run_id);
  w.pid(m.pid);
  w.vendor(static_cast<swarm::BusVendor>(m.vendor));
  w.participant_guid(m.participant_guid);
  w.state(static_cast<swarm::ProcessState>(m.state));
  w.message(m.message);
  swarm::Event& e = w.peer_event();
  e.kind(static_cast<swarm::EventKind>(m.event.kind));
  e.drone(m.event.drone);
  e.tick(m.event.tick);
  e.t(m.event.t);
  e.detected_by(static_cast<swarm::Detection>(m.event.detected_by));
  e.silent_s(m.event.silent_s);
  e.writers_not_alive(m.event.writers_not_alive);
  swarm::NodeReport& r = w.report();
  r.rejected(m.report.rejected);
  r.ticks(m.report.ticks);
  r.skipped(m.report.skipped);
  r.late(m.report.late);
  r.command_misses(m.report.command_misses);
  r.late_wakeups(m.report.late_wakeups);
  r.age_us(m.report.age_us);
  w.tick(m.tick);
  w.samples_sent(m.samples_sent);
  w.samples_received(m.samples_received);
  w.deadline_misses(m.deadline_misses);
  w.stamp_wall_ns(m.stamp_wall_ns);
}
inline bool from_wire(const swarm::Status& w, StatusMsg& m) {
  m.id = w.id();
  m.run_id = w.run_id();
  m.pid = w.pid();
  m.participant_guid = w.participant_guid();
  m.message = w.message();
  const swarm::Event& e = w.peer_event();
  m.event.drone = e.drone();
  m.event.tick = e.tick();
  m.event.t = e.t();
  m.event.silent_s = e.silent_s();
  m.event.writers_not_alive = e.writers_not_alive();
  const swarm::NodeReport& r = w.report();
  m.report.rejected = r.rejected();
  m.report.ticks = r.ticks();
  m.report.skipped = r.skipped();
  m.report.late = r.late();
  m.report.command_misses = r.command_misses();
  m.report.late_wakeups = r.late_wakeups();
  m.report.age_us = r.age_us();
  m.tick = w.tick();
  m.samples_sent = w.samples_sent();
  m.samples_received = w.samples_received();
  m.deadline_misses = w.deadline_misses();
  m.stamp_wall_ns = w.stamp_wall_ns();
  return enum_from_wire(w.kind(), ProcessKind::orchestrator, m.kind) &&
         enum_from_wire(w.vendor(), Vendor::memory, m.vendor) &&
         enum_from_wire(w.state(), ProcessState::failed, m.state) &&
         enum_from_wire(e.kind(), EventKind::plant_lost, m.event.kind) &&
         enum_from_wire(e.detected_by(), Detection::liveliness, m.event.detected_by);
}

// The plain enums are declared with the IDL's enumerator values.
static_assert(swarm::RUN_STOP == static_cast<int>(RunCommand::stop));
static_assert(swarm::TIME_REALTIME == static_cast<int>(TimeMode::realtime));
static_assert(swarm::PROCESS_ORCHESTRATOR == static_cast<int>(ProcessKind::orchestrator));
static_assert(swarm::VENDOR_MEMORY == static_cast<int>(Vendor::memory));
static_assert(swarm::VENDOR_CYCLONE == static_cast<int>(Vendor::cyclone));
static_assert(swarm::STATE_FAILED == static_cast<int>(ProcessState::failed));
static_assert(swarm::EVENT_PLANT_LOST == static_cast<int>(EventKind::plant_lost));
static_assert(swarm::DETECTED_BY_LIVELINESS == static_cast<int>(Detection::liveliness));

}  // namespace swarmsim::bus::detail::fast
