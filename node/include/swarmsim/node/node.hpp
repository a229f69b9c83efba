#pragma once
// What every DDS process of a run shares: its options, the QoS of the run's topics, the lockstep
// window, and bounded waits that watch the stop flag. The tick protocol is in docs/ARCHITECTURE.md.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "swarmsim/bus/bus.hpp"
#include "swarmsim/scenario/scenario.hpp"

namespace swarmsim::node {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;
inline constexpr auto kPollSlice = std::chrono::milliseconds(50);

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

// QoS of the ErrorState topic (every endpoint of a run uses the same): lockstep is always reliable
// (the link model decides losses); in real time it follows the scenario's default link: a
// best-effort (UDP-like) link -> BEST_EFFORT KEEP_LAST 1, otherwise (TCP-like, ideal) RELIABLE
// with 1 s of history.
bus::QosProfile error_state_qos(const Scenario& s, bus::TimeMode mode);

// faults.lease_s as a duration.
std::chrono::nanoseconds lease_of(const Scenario& s);

// `base` with the scenario's fault detection (DEADLINE = LIVELINESS lease = faults.lease_s): every
// endpoint of the per-tick topics (SwarmState, ErrorState, Command) uses it or a variant below, writers
// and readers alike.
bus::QosProfile with_faults(bus::QosProfile base, const Scenario& s);
// The Command topic's: with_faults, its liveliness lease twice the deadline. A dead agent's deadline and
// lease both run from its last packet; Cyclone ends an instance's deadline when its writer's liveliness
// lapses first, so with equal periods only the plant's backstop would name it (docs/FAULTS.md).
bus::QosProfile command_qos(bus::QosProfile base, const Scenario& s);
// The ErrorState topic's: error_state_qos with faults, its deadline half a lease (agents lose a dead
// neighbour before the plant loses anyone, so a dead agent stalls no one else into looking dead).
bus::QosProfile neighbour_qos(const Scenario& s, bus::TimeMode mode);

// BusConfig::max_participants of every participant of a run: at least the N + 2 processes with a
// margin (a late or restarted agent), and never below 48, because on loopback the participant
// index space 0..max-1 of a domain is shared by every run on it: runs of different sizes on one
// domain must all fit in, and announce to, the same range.
inline int bus_capacity(const Scenario& s) { return std::max(static_cast<int>(s.drones.size()) + 8, 48); }

// Waits until every (endpoint, count) pair is matched, the timeout passes or stop is set; `why` says
// which was not (or "stopped").
struct MatchGoal {
  const bus::Endpoint* endpoint;
  int count;
  const char* what;
};
bool wait_all_matched(const std::vector<MatchGoal>& goals, std::chrono::nanoseconds timeout,
                      const std::atomic<bool>& stop, std::string& why);

// The orchestrator's RunControl `command` for this run (transient-local: a late reader gets it).
std::optional<bus::RunControlMsg> wait_run_command(bus::Reader<bus::RunControlMsg>& r, const NodeOptions& o,
                                                   bus::RunCommand command, std::chrono::nanoseconds timeout,
                                                   const std::atomic<bool>& stop);

// Real time: waits for the wall-clock instant `wall_ns` (CLOCK_REALTIME, absolute); false if stop was set.
bool sleep_until_wall(std::int64_t wall_ns, const std::atomic<bool>& stop);
// Real time: the control period in ns.
std::int64_t tick_ns(const Scenario& s);

// Median, 99th percentile and maximum of a sample (sorted in place); 0 for none.
struct Percentiles {
  double median = 0.0, p99 = 0.0, max = 0.0;
};
Percentiles percentiles(std::vector<double>& v);

}  // namespace swarmsim::node
