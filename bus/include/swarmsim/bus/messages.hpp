#pragma once
// Plain message structs mirroring idl/swarm.idl field by field: what the rest of swarmsim sees.
// Frames: W = inertial NED, B = body, F = formation frame. SI units. Doubles travel bit for bit.
// Wall stamps: std::chrono::system_clock ns since the Unix epoch (see wall_clock.hpp).
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace swarmsim::bus {

// Strings longer than this are refused by Writer::write (returns false) on every vendor.
inline constexpr std::size_t kMaxStringLength = 255;

enum class Vendor : std::int32_t { fast = 0, cyclone = 1, memory = 2 };
enum class RunCommand : std::int32_t { prepare = 0, start = 1, stop = 2 };
enum class TimeMode : std::int32_t { lockstep = 0, realtime = 1 };
enum class ProcessKind : std::int32_t { plant = 0, agent = 1, orchestrator = 2 };
enum class ProcessState : std::int32_t { starting = 0, ready = 1, running = 2, done = 3, failed = 4 };
enum class EventKind : std::int32_t {
  none = 0, agent_lost = 1, agent_back = 2, neighbour_lost = 3, neighbour_back = 4, plant_lost = 5 };
enum class Detection : std::int32_t { none = 0, deadline = 1, timeout = 2, liveliness = 3 };

// Agent j -> every agent, once per control tick (thesis 3.81). Key: id.
struct ErrorStateMsg {
  std::int32_t id = 0;                  // sender drone id
  std::int64_t seq = 0;                 // sender's control tick index
  double t_send = 0.0;                  // sim time of computation [s]
  std::int64_t stamp_wall_ns = 0;       // sender wall clock at write [ns]
  std::array<double, 3> p_e{};          // p_je in F [m]
  std::array<double, 3> v_e{};          // v_je in F [m/s]
  bool operator==(const ErrorStateMsg&) const = default;
};

// One drone's rigid-body state (3.76): an element of SwarmStateMsg.
struct DroneStateMsg {
  std::int32_t id = 0;
  std::array<double, 3> rho{};          // position in W (NED) [m]
  std::array<double, 3> v{};            // velocity in W [m/s]
  std::array<double, 4> q{1.0, 0.0, 0.0, 0.0};  // (w, x, y, z), rotation B -> W
  std::array<double, 3> w{};            // angular velocity in B [rad/s]
  bool on_ground = false;
  bool operator==(const DroneStateMsg&) const = default;
};

// Writer::write refuses a SwarmStateMsg with more drones than this (the IDL's sequence bound).
inline constexpr std::size_t kMaxSwarmDrones = 128;
// BusConfig::max_participants is at most this (participant ids above it run out of RTPS ports).
inline constexpr int kMaxParticipants = 120;

// Plant -> agents, once per control tick: every flying drone's state. Keyless.
struct SwarmStateMsg {
  std::int64_t tick = 0;                // control tick
  double t = 0.0;                       // sim time [s]
  std::vector<DroneStateMsg> drones;    // scenario order
  bool operator==(const SwarmStateMsg&) const = default;
};

// Agent -> plant, once per control tick (3.76). Key: id.
struct CommandMsg {
  std::int32_t id = 0;
  std::int64_t tick = 0;                // the DroneState tick this answers
  double f = 0.0;                       // total thrust along -e3 of B [N]
  std::array<double, 3> tau{};          // moment in B [N m]
  std::int32_t status = 0;              // controller's typed status as an integer (0 = ok)
  std::int64_t stamp_wall_ns = 0;
  std::array<double, 3> p_e{};          // the agent's own error state of this tick (3.81), in F [m], for the record
  std::array<double, 3> v_e{};          // in F [m/s]
  bool operator==(const CommandMsg&) const = default;
};

// What the plant integrated one drone with over a tick (3.76), after its actuator policy.
struct ActuationMsg {
  std::int32_t id = 0;
  double f = 0.0;                       // total thrust along -e3 of B [N]
  std::array<double, 3> tau{};          // moment in B [N m]
  bool operator==(const ActuationMsg&) const = default;
};

// Plant -> orchestrator, once per lockstep tick when every answer is in: the states it published, the
// commands that answered them and what it integrated with (what the results are written from). Keyless.
struct TickRecordMsg {
  std::int64_t tick = 0;                // control tick
  double t = 0.0;                       // sim time [s]
  std::vector<DroneStateMsg> drones;    // the tick's SwarmState, scenario order
  std::vector<CommandMsg> commands;     // the answers that came (a lost agent's is missing), scenario order
  std::vector<ActuationMsg> applied;    // every flying drone's input over [t, t + tick), scenario order
  bool operator==(const TickRecordMsg&) const = default;
};

// Orchestrator -> plant: the newest lockstep tick it has recorded (flow control). Keyless.
struct ClockMsg {
  std::int64_t tick = 0;
  double t = 0.0;                       // sim time [s]
  bool operator==(const ClockMsg&) const = default;
};

// Orchestrator -> all. Keyless; transient-local (late joiners get the latest commands).
struct RunControlMsg {
  std::string run_id;
  RunCommand command = RunCommand::prepare;
  TimeMode time_mode = TimeMode::lockstep;
  std::int64_t t0_wall_ns = 0;          // wall time of sim time 0 (real time) [ns]
  double duration_s = 0.0;              // run length in sim time [s]
  std::int32_t n_drones = 0;
  std::uint64_t seed = 0;
  bool operator==(const RunControlMsg&) const = default;
};

// Something a process noticed about a peer (docs/FAULTS.md), as data.
struct EventMsg {
  EventKind kind = EventKind::none;     // none: the Status carries no event
  std::int32_t drone = 0;               // the drone whose agent (or the plant, 0) it is about
  std::int64_t tick = 0;                // the reporter's control tick when it noticed
  double t = 0.0;                       // sim time of that tick [s]
  Detection detected_by = Detection::none;
  double silent_s = 0.0;                // wall time since the peer was last heard [s]
  std::int32_t writers_not_alive = 0;   // matched writers whose liveliness lapsed, at the reporter's reader
  bool operator==(const EventMsg&) const = default;
};

// A node's figures at the end of its run (real-time fields stay 0 in lockstep).
struct NodeReportMsg {
  std::array<std::uint64_t, 5> rejected{};  // dropped at its edge: non_finite, unknown_id, absurd, stale, future
  std::int64_t ticks = 0;               // ticks it ran
  std::int64_t skipped = 0;             // agent: states it had no time for
  std::int64_t late = 0;                // agent: commands written after the plant integrated
  std::uint64_t command_misses = 0;     // plant: commands that had not come when due
  std::uint64_t late_wakeups = 0;       // plant: ticks it woke more than a tick late
  std::array<double, 3> age_us{};       // agent: age of the neighbour samples used: median, p99, max [us]
  bool operator==(const NodeReportMsg&) const = default;
};

// Every process -> orchestrator ("who is here"). Key: (kind, id); transient-local.
struct StatusMsg {
  ProcessKind kind = ProcessKind::agent;
  std::int32_t id = 0;                  // drone id for agents, 0 otherwise
  std::string run_id;
  std::int32_t pid = 0;
  Vendor vendor = Vendor::memory;
  std::string participant_guid;         // Participant::guid()
  ProcessState state = ProcessState::starting;
  std::string message;                  // for people
  EventMsg event;                       // what it noticed, as data
  NodeReportMsg report;                 // with done (and failed): its end-of-run figures
  std::int64_t tick = 0;
  std::uint64_t samples_sent = 0;
  std::uint64_t samples_received = 0;
  std::uint64_t deadline_misses = 0;
  std::int64_t stamp_wall_ns = 0;
  bool operator==(const StatusMsg&) const = default;
};

const char* to_string(Vendor v);
const char* to_string(RunCommand c);
const char* to_string(TimeMode m);
const char* to_string(ProcessKind k);
const char* to_string(ProcessState s);
const char* to_string(EventKind k);
const char* to_string(Detection d);

}  // namespace swarmsim::bus
