#pragma once
// Plain message <-> idlc C type, field by field. to_wire's strings point into the plain message, which must
// outlive the dds_write call. from_wire returns false for an enum value the plain type does not define.
#include <algorithm>
#include <iterator>
#include <vector>

#include "../topics.hpp"
#include "swarm_idl_cyclone/swarm.h"

namespace swarmsim::bus::detail::cyclone {

template <class T>
struct Wire;
template <> struct Wire<ErrorStateMsg> { using type = swarm_ErrorState; static const dds_topic_descriptor_t* desc() { return &swarm_ErrorState_desc; } };
template <> struct Wire<SwarmStateMsg> { using type = swarm_SwarmState; static const dds_topic_descriptor_t* desc() { return &swarm_SwarmState_desc; } };
template <> struct Wire<TickRecordMsg> { using type = swarm_TickRecord; static const dds_topic_descriptor_t* desc() { return &swarm_TickRecord_desc; } };
template <> struct Wire<CommandMsg> { using type = swarm_Command; static const dds_topic_descriptor_t* desc() { return &swarm_Command_desc; } };
template <> struct Wire<ClockMsg> { using type = swarm_Clock; static const dds_topic_descriptor_t* desc() { return &swarm_Clock_desc; } };
template <> struct Wire<RunControlMsg> { using type = swarm_RunControl; static const dds_topic_descriptor_t* desc() { return &swarm_RunControl_desc; } };
template <> struct Wire<StatusMsg> { using type = swarm_Status; static const dds_topic_descriptor_t* desc() { return &swarm_Status_desc; } };

template <std::size_t N>
void copy_in(const std::array<double, N>& a, double (&c)[N]) { std::copy(a.begin(), a.end(), std::begin(c)); }
template <std::size_t N>
void copy_out(const double (&c)[N], std::array<double, N>& a) { std::copy(std::begin(c), std::end(c), a.begin()); }
inline char* c_str(const std::string& s) { return const_cast<char*>(s.c_str()); }  // dds_write only reads it
inline std::string from_c(const char* s) { return s ? std::string(s) : std::string(); }

inline void to_wire(const ErrorStateMsg& m, swarm_ErrorState& w) {
  w.id = m.id;
  w.seq = m.seq;
  w.t_send = m.t_send;
  w.stamp_wall_ns = m.stamp_wall_ns;
  copy_in(m.p_e, w.p_e);
  copy_in(m.v_e, w.v_e);
}
inline bool from_wire(const swarm_ErrorState& w, ErrorStateMsg& m) {
  m.id = w.id;
  m.seq = w.seq;
  m.t_send = w.t_send;
  m.stamp_wall_ns = w.stamp_wall_ns;
  copy_out(w.p_e, m.p_e);
  copy_out(w.v_e, m.v_e);
  return true;
}

inline void to_wire(const DroneStateMsg& m, swarm_DroneState& w) {
  w.id = m.id;
  copy_in(m.rho, w.rho);
  copy_in(m.v, w.v);
  copy_in(m.q, w.q);
  copy_in(m.w, w.w);
  w.on_ground = m.on_ground;
}
inline void from_wire(const swarm_DroneState& w, DroneStateMsg& m) {
  m.id = w.id;
  copy_out(w.rho, m.rho);
  copy_out(w.v, m.v);
  copy_out(w.q, m.q);
  copy_out(w.w, m.w);
  m.on_ground = w.on_ground;
}

inline void to_wire(const CommandMsg& m, swarm_Command& w) {
  w.id = m.id;
  w.tick = m.tick;
  w.f = m.f;
  copy_in(m.tau, w.tau);
  w.status = m.status;
  w.stamp_wall_ns = m.stamp_wall_ns;
  copy_in(m.p_e, w.p_e);
  copy_in(m.v_e, w.v_e);
}
inline bool from_wire(const swarm_Command& w, CommandMsg& m) {
  m.id = w.id;
  m.tick = w.tick;
  m.f = w.f;
  copy_out(w.tau, m.tau);
  m.status = w.status;
  m.stamp_wall_ns = w.stamp_wall_ns;
  copy_out(w.p_e, m.p_e);
  copy_out(w.v_e, m.v_e);
  return true;
}

inline void to_wire(const ActuationMsg& m, swarm_Actuation& w) {
  w.id = m.id;
  w.f = m.f;
  copy_in(m.tau, w.tau);
}
inline void from_wire(const swarm_Actuation& w, ActuationMsg& m) {
  m.id = w.id;
  m.f = w.f;
  copy_out(w.tau, m.tau);
}

// An idlc sequence over the writer's scratch buffer (which must outlive the dds_write call), and back.
template <class Seq, class W, class P>
void to_sequence(const std::vector<P>& plain, Seq& seq, std::vector<W>& scratch) {
  scratch.resize(plain.size());
  for (std::size_t i = 0; i < plain.size(); ++i) to_wire(plain[i], scratch[i]);
  seq._maximum = seq._length = static_cast<std::uint32_t>(scratch.size());
  seq._buffer = scratch.data();
  seq._release = false;
}
template <class Seq, class P>
void from_sequence(const Seq& seq, std::vector<P>& plain) {
  plain.resize(seq._length);
  for (std::size_t i = 0; i < plain.size(); ++i) from_wire(seq._buffer[i], plain[i]);
}

inline void to_wire(const SwarmStateMsg& m, swarm_SwarmState& w, std::vector<swarm_DroneState>& scratch) {
  w.tick = m.tick;
  w.t = m.t;
  to_sequence(m.drones, w.drones, scratch);
}
inline bool from_wire(const swarm_SwarmState& w, SwarmStateMsg& m) {
  m.tick = w.tick;
  m.t = w.t;
  from_sequence(w.drones, m.drones);
  return true;
}

struct TickRecordScratch {
  std::vector<swarm_DroneState> drones;
  std::vector<swarm_Command> commands;
  std::vector<swarm_Actuation> applied;
};
inline void to_wire(const TickRecordMsg& m, swarm_TickRecord& w, TickRecordScratch& scratch) {
  w.tick = m.tick;
  w.t = m.t;
  to_sequence(m.drones, w.drones, scratch.drones);
  to_sequence(m.commands, w.commands, scratch.commands);
  to_sequence(m.applied, w.applied, scratch.applied);
}
inline bool from_wire(const swarm_TickRecord& w, TickRecordMsg& m) {
  m.tick = w.tick;
  m.t = w.t;
  from_sequence(w.drones, m.drones);
  from_sequence(w.commands, m.commands);
  from_sequence(w.applied, m.applied);
  return true;
}

inline void to_wire(const ClockMsg& m, swarm_Clock& w) {
  w.tick = m.tick;
  w.t = m.t;
}
inline bool from_wire(const swarm_Clock& w, ClockMsg& m) {
  m.tick = w.tick;
  m.t = w.t;
  return true;
}

inline void to_wire(const RunControlMsg& m, swarm_RunControl& w) {
  w.run_id = c_str(m.run_id);
  w.run_command = static_cast<swarm_RunCommand>(m.command);
  w.time_mode = static_cast<swarm_TimeMode>(m.time_mode);
  w.t0_wall_ns = m.t0_wall_ns;
  w.duration_s = m.duration_s;
  w.n_drones = m.n_drones;
  w.seed = m.seed;
}
inline bool from_wire(const swarm_RunControl& w, RunControlMsg& m) {
  m.run_id = from_c(w.run_id);
  m.t0_wall_ns = w.t0_wall_ns;
  m.duration_s = w.duration_s;
  m.n_drones = w.n_drones;
  m.seed = w.seed;
  return enum_from_wire(w.run_command, RunCommand::stop, m.command) &&
         enum_from_wire(w.time_mode, TimeMode::realtime, m.time_mode);
}

inline void to_wire(const StatusMsg& m, swarm_Status& w) {
  w.kind = static_cast<swarm_ProcessKind>(m.kind);
  w.id = m.id;
  w.run_id = c_str(m.run_id);
  w.pid = m.pid;
  w.vendor = static_cast<swarm_BusVendor>(m.vendor);
  w.participant_guid = c_str(m.participant_guid);
  w.state = static_cast<swarm_ProcessState>(m.state);
  w.message = c_str(m.message);
  w.peer_event.kind = static_cast<swarm_EventKind>(m.event.kind);
  w.peer_event.drone = m.event.drone;
  w.peer_event.tick = m.event.tick;
  w.peer_event.t = m.event.t;
  w.peer_event.detected_by = static_cast<swarm_Detection>(m.event.detected_by);
  w.peer_event.silent_s = m.event.silent_s;
  w.peer_event.writers_not_alive = m.event.writers_not_alive;
  std::copy(m.report.rejected.begin(), m.report.rejected.end(), std::begin(w.report.rejected));
  w.report.ticks = m.report.ticks;
  w.report.skipped = m.report.skipped;
  w.report.late = m.report.late;
  w.report.command_misses = m.report.command_misses;
  w.report.late_wakeups = m.report.late_wakeups;
  copy_in(m.report.age_us, w.report.age_us);
  w.tick = m.tick;
  w.samples_sent = m.samples_sent;
  w.samples_received = m.samples_received;
  w.deadline_misses = m.deadline_misses;
  w.stamp_wall_ns = m.stamp_wall_ns;
}
inline bool from_wire(const swarm_Status& w, StatusMsg& m) {
  m.id = w.id;
  m.run_id = from_c(w.run_id);
  m.pid = w.pid;
  m.participant_guid = from_c(w.participant_guid);
  m.message = from_c(w.message);
  m.event.drone = w.peer_event.drone;
  m.event.tick = w.peer_event.tick;
  m.event.t = w.peer_event.t;
  m.event.silent_s = w.peer_event.silent_s;
  m.event.writers_not_alive = w.peer_event.writers_not_alive;
  std::copy(std::begin(w.report.rejected), std::end(w.report.rejected), m.report.rejected.begin());
  m.report.ticks = w.report.ticks;
  m.report.skipped = w.report.skipped;
  m.report.late = w.report.late;
  m.report.command_misses = w.report.command_misses;
  m.report.late_wakeups = w.report.late_wakeups;
  copy_out(w.report.age_us, m.report.age_us);
  m.tick = w.tick;
  m.samples_sent = w.samples_sent;
  m.samples_received = w.samples_received;
  m.deadline_misses = w.deadline_misses;
  m.stamp_wall_ns = w.stamp_wall_ns;
  return enum_from_wire(w.kind, ProcessKind::orchestrator, m.kind) &&
         enum_from_wire(w.vendor, Vendor::memory, m.vendor) &&
         enum_from_wire(w.state, ProcessState::failed, m.state) &&
         enum_from_wire(w.peer_event.kind, EventKind::plant_lost, m.event.kind) &&
         enum_from_wire(w.peer_event.detected_by, Detection::liveliness, m.event.detected_by);
}

// What a writer keeps between writes for the wire form of T (only sequences need one).
struct NoScratch {};
template <class T>
struct Scratch { using type = NoScratch; };
template <> struct Scratch<SwarmStateMsg> { using type = std::vector<swarm_DroneState>; };
template <> struct Scratch<TickRecordMsg> { using type = TickRecordScratch; };
template <class T, class W>
void to_wire(const T& m, W& w, NoScratch&) { to_wire(m, w); }

// The plain enums are declared with the IDL's enumerator values (in order, from 0).
static_assert(swarm_RUN_STOP == static_cast<int>(RunCommand::stop));
static_assert(swarm_TIME_REALTIME == static_cast<int>(TimeMode::realtime));
static_assert(swarm_PROCESS_ORCHESTRATOR == static_cast<int>(ProcessKind::orchestrator));
static_assert(swarm_VENDOR_MEMORY == static_cast<int>(Vendor::memory));
static_assert(swarm_STATE_FAILED == static_cast<int>(ProcessState::failed));
static_assert(swarm_EVENT_PLANT_LOST == static_cast<int>(EventKind::plant_lost));
static_assert(swarm_DETECTED_BY_LIVELINESS == static_cast<int>(Detection::liveliness));

}  // namespace swarmsim::bus::detail::cyclone
