#pragma once
// The processes of the dds backend as functions over a bus::Participant, so the same code runs in
// swarm-plant / swarm-agent / swarm (over Fast DDS or Cyclone) and in tests (over the memory bus).
//
// Lockstep (DESIGN 3): the plant owns sim time. Per tick k it publishes every flying drone's state;
// each agent publishes its error state (3.81), waits for every flying neighbour's error state of
// tick k, feeds them through its seeded link models (sim time), and answers with its command; the
// plant integrates only when it has all commands. Transport is reliable and in order, so the run is
// deterministic and equals run_inproc of the same scenario, to the bit.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "swarmsim/bus/bus.hpp"
#include "swarmsim/scenario/scenario.hpp"
#include "swarmsim/sim/inproc.hpp"

namespace swarmsim::dds {

using namespace std::chrono_literals;

struct NodeOptions {
  std::string run_id;                               // RunControl/Status must carry it
  bus::TimeMode time_mode = bus::TimeMode::lockstep;
  std::chrono::nanoseconds discovery_timeout = 60s; // all readers/writers matched
  std::chrono::nanoseconds tick_timeout = 10s;      // lockstep: longest wait for one tick's data (a
                                                    // backstop: the deadline QoS, Scenario::faults, acts first)
  std::int64_t fault_stall_at_tick = -1;            // agent, fault drill: at this tick its control loop stops
                                                    // for good while its DDS threads run (-1: never)
};

// Lockstep flow control: the plant runs at most this many ticks ahead of the orchestrator's
// record (the orchestrator acknowledges with Clock{tick}); well below the readers' history depth
// (bus::QosProfile::lockstep().depth), so a stalled orchestrator loses nothing.
inline constexpr std::int64_t kLockstepWindow = 16;

// Exit codes of the nodes (also the processes').
inline constexpr int kNodeOk = 0;
inline constexpr int kNodeFailed = 1;         // bus error, protocol violation
inline constexpr int kNodeDiscoveryTimeout = 3;
inline constexpr int kNodePeerLost = 5;       // a peer stopped answering (its data never came)
inline constexpr int kNodeStopped = 130;      // stop flag (SIGINT/SIGTERM)

// swarm-plant: integrates every flying drone, owns sim time.
int run_plant_node(const Scenario& s, bus::Participant& p, const NodeOptions& o, const std::atomic<bool>& stop);

// swarm-agent --id ID: drone ID's controller. `links` (optional) receives the statistics of its
// incoming links (links.json entries) when the run ends.
int run_agent_node(const Scenario& s, DroneId id, bus::Participant& p, const NodeOptions& o,
                   const std::atomic<bool>& stop, nlohmann::json* links = nullptr);

// The orchestrator's side: waits until every node is ready, starts the run, gathers what the
// metrics need from the bus and returns the same RunOutput as run_inproc. `peers_alive(running)` is
// polled (the launcher's child check): a non-empty answer is fatal — before t = 0 it aborts with
// std::runtime_error; once running, the ticks recorded so far are thrown as sim::RunFailed.
struct CollectorOptions {
  NodeOptions node;
  bool record_trajectories = true;
  std::function<std::string(bool running)> peers_alive;
  std::function<void(const std::string&)> log;  // progress lines (discovery time, ...)
};
sim::RunOutput run_collector(const Scenario& s, bus::Participant& p, const CollectorOptions& o,
                             const std::atomic<bool>& stop);

// Counts of remote endpoints each node waits for (self-matches included: every vendor counts a
// reader and a writer of one participant as matched).
int flying_count(const Scenario& s);

// QoS of the ErrorState topic (every endpoint of a run uses the same): lockstep is always reliable
// (the link model decides losses); in real time it follows the scenario's default link: a
// best-effort (UDP-like) link -> BEST_EFFORT KEEP_LAST 1, otherwise (TCP-like, ideal) RELIABLE
// with 1 s of history.
bus::QosProfile error_state_qos(const Scenario& s, bus::TimeMode mode);

// faults.lease_s as a duration.
inline std::chrono::nanoseconds lease_of(const Scenario& s) {
  return std::chrono::nanoseconds(static_cast<std::int64_t>(s.faults.lease_s * 1e9));
}

// `base` with the scenario's fault detection (DEADLINE = LIVELINESS lease = faults.lease_s): every
// endpoint of the per-tick topics (SwarmState, ErrorState, Command) uses it, writers and readers alike.
bus::QosProfile with_faults(bus::QosProfile base, const Scenario& s);
// The ErrorState topic's: error_state_qos with faults, its deadline half a lease (agents lose a dead
// neighbour before the plant loses anyone, so a dead agent stalls no one else into looking dead).
bus::QosProfile neighbour_qos(const Scenario& s, bus::TimeMode mode);

// BusConfig::max_participants of every participant of a run: at least the N + 2 processes with a
// margin (a late or restarted agent), and never below 48, because on loopback the participant
// index space 0..max-1 of a domain is shared by every run on it: runs of different sizes on one
// domain must all fit in, and announce to, the same range.
inline int bus_capacity(const Scenario& s) { return std::max(static_cast<int>(s.drones.size()) + 8, 48); }

}  // namespace swarmsim::dds
