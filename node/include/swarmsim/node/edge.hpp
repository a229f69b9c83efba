#pragma once
// The nodes' edge: every sample taken from the bus is checked before it can reach a controller, the
// integrator or the metrics. A rejected sample is dropped and counted by reason (docs/FAULTS.md).
// Non-finite: a time, a thrust or a torque (a correct controller's output is finite, its safe output
// too). A drone's state and an error state may be non-finite: a run that diverged, which the in-process
// run records and the sanity monitor flags (non_finite_state); the dds run carries it the same way.
// Pure: no DDS, no clocks. k is the taking node's current control tick.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "swarmsim/bus/messages.hpp"
#include "swarmsim/scenario/scenario.hpp"
#include "swarmsim/scenario/setup.hpp"

namespace swarmsim::node {

enum class Reject { non_finite, unknown_id, absurd, stale, future };
inline constexpr std::size_t kRejectKinds = 5;
const char* to_string(Reject r);

// Absurd: a sample no correct node can send, whatever the swarm does (any finite magnitude can be
// legal, so none is bounded): a time that is not its tick's, a non-unit attitude, an actuation
// outside the scenario's actuator limits, a tick before the first, a command status no controller has.
inline constexpr double kUnitQuatTolerance = 1e-6;  // the plant renormalises q_WB every RK4 substep
// CommandMsg::status takes the values 0 .. kCommandStatusCount - 1 (agent::Status; any other is absurd).
inline constexpr std::int32_t kCommandStatusCount = 6;

class Edge {
 public:
  explicit Edge(const Scenario& s) : s_(s) {}
  // True if m may pass; else counts why. Ticks: an ErrorState/Command/SwarmState of a tick before k is
  // stale (a replay), one more than `ahead` ticks after k is from the future.
  bool pass(const bus::ErrorStateMsg& m, std::int64_t k, std::int64_t ahead = 1);
  bool pass(const bus::CommandMsg& m, std::int64_t k, std::int64_t ahead = 0);
  bool pass(const bus::SwarmStateMsg& m, std::int64_t k, std::int64_t ahead = 0);
  bool pass(const bus::TickRecordMsg& m, std::int64_t k, std::int64_t ahead = 0);  // its commands answer its tick
  bool pass(const bus::ClockMsg& m, std::int64_t k);  // the orchestrator never acknowledges a tick not yet run
  std::uint64_t count(Reject r) const { return counts_[static_cast<std::size_t>(r)]; }
  std::uint64_t total() const;
  // Every count, in Reject order (what a node's end-of-run report carries).
  const std::array<std::uint64_t, kRejectKinds>& counts() const { return counts_; }

 private:
  bool reject(Reject r);
  bool flying(std::int32_t id) const;
  bool pass_drones(const std::vector<bus::DroneStateMsg>& drones);
  bool within_limits(const bus::ActuationMsg& a) const;  // what PlantStep can apply: limited, or motors off
  bool at_tick(double t, std::int64_t tick) const { return t == tick_time(s_, tick); }  // same scenario, same double
  bool tick_ok(std::int64_t tick, std::int64_t k, std::int64_t ahead);
  const Scenario& s_;
  std::array<std::uint64_t, kRejectKinds> counts_{};
};

}  // namespace swarmsim::node
