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

// Plant -> orchestrator, once per lockstep tick when every answer is in: the states it published and the
// commands that answered them (what the results are written from). Keyless.
struct TickRecordMsg {
  std::int64_t tick = 0;                // control tick
  double t = 0.0;                       // sim time [s]
  std::vector<DroneStateMsg> drones;    // the tick's SwarmState, scenario order
  std::vector<CommandMsg> commands;     // the answers that came (a lost agent's is missing), scenario order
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

// Every process -> orchestrator ("who is here"). Key: (kind, id); transient-local.
struct StatusMsg {
  ProcessKind kind = ProcessKind::agent;
  std::int32_t id = 0;                  // drone id for agents, 0 otherwise
  std::string run_id;
  std::int32_t pid = 0;
  Vendor vendor = Vendor::memory;
  std::string participant_guid;         // Participant::guid()
  ProcessState state = ProcessState::starting;
  std::string message;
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

}  // namespace swarmsim::bus
