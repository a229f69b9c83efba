#pragma once
// A run's verdict: what it recorded, what it lost and what it shows, decided once where the run ends
// (metrics.json "verdict"; schema and status precedence in docs/RESULTS.md). Every consumer reads it.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "swarmsim/scenario/scenario.hpp"

namespace swarmsim::sim {

// A process the run lost: who, when (sim time [s] and tick, if known) and what noticed it.
struct LostProcess {
  std::string who;                    // "agent" | "plant"
  std::optional<DroneId> id;          // the agent's drone; none for the plant
  std::optional<double> t;            // [s]
  std::optional<std::int64_t> tick;
  std::string detected_by;            // liveliness, deadline, timeout, exit, failed, neighbour_lost, report_missing
};

struct RunVerdict {
  std::string status = "ok";          // failed > incomplete > unphysical > collided > ok
  bool whole = true;                  // every planned tick recorded and no process lost
  std::int64_t ticks_planned = 0, ticks_recorded = 0;
  double recorded_s = 0.0;            // sim seconds covered by the recorded ticks
  std::vector<LostProcess> lost;
  std::int64_t collisions = 0;              // collision episodes
  std::int64_t left_physics = 0;            // episodes of flip, non_finite_state, ground_strike, left_arena
  std::int64_t beyond_actuator_limits = 0;  // episodes of thrust demand beyond body.max_thrust_N
  std::int64_t controller_degraded = 0;
  bool under_resolved = false;        // some pair's relative motion in one tick exceeded the collision distance
  std::optional<std::string> realtime;  // "held" | "not_held" | "unknown"; none: not a real-time run
  std::vector<std::string> reasons;   // one line per thing that is not ok
};

inline const std::vector<std::string>& run_status_values() {
  static const std::vector<std::string> v{"ok", "collided", "unphysical", "incomplete", "failed"};
  return v;
}

// The sanity kinds whose episodes are states that left physics (docs/RESULTS.md, sanity).
inline const std::vector<std::string>& left_physics_kinds() {
  static const std::vector<std::string> k{"flip", "non_finite_state", "ground_strike", "left_arena"};
  return k;
}

// Judges a run from its metrics (ticks, collisions, sanity, events, realtime, failure, under_resolved).
RunVerdict judge_run(const nlohmann::json& metrics, std::int64_t ticks_planned, double tick_s);
// Writes metrics["verdict"] for a run of `s` (the one place a backend's run is judged).
void add_verdict(nlohmann::json& metrics, const Scenario& s);

// metrics["verdict"] of a metrics.json; throws std::runtime_error naming a missing or wrong key.
RunVerdict verdict_from_json(const nlohmann::json& metrics);
nlohmann::json to_json(const RunVerdict& v);
// whole, no collision, nothing that left physics (sweeps, margins, the atlas).
bool safe(const RunVerdict& v);

}  // namespace swarmsim::sim
