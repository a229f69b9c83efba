#pragma once
// The physical-sanity monitor: from the true states and the applied commands of every tick, whichever
// backend ran it, the moments a run left physics or the law's domain (docs/RESULTS.md, sanity).
// Each becomes an episode: its kind, drone, start time, extreme value and length.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "swarmsim/scenario/scenario.hpp"
#include "swarmsim/sim/frame.hpp"

namespace swarmsim::sim {

enum class Sanity { flip, beyond_actuator_limits, ground_strike, ground_contact, left_arena, non_finite_state,
                    controller_degraded };
inline constexpr std::size_t kSanityKinds = 7;
const char* to_string(Sanity k);

// Thresholds (why each: docs/RESULTS.md).
inline constexpr double kFlipTiltDeg = 90.0;          // thrust axis below the horizon: upside down
inline constexpr double kStrikeSpeed_mps = 0.5;       // downward speed on reaching the ground (assumed)
inline constexpr double kAirborneAltitude_m = 0.05;   // above this once, the drone has taken off
inline constexpr double kArenaMargin_m = 5.0;         // beyond the box of every start and reference

class SanityMonitor {
 public:
  explicit SanityMonitor(const Scenario& s);
  void add(const TickFrame& f);
  // {"events": [...], "counts": {kind: n}, "thresholds": {...}}
  nlohmann::json json() const;
  std::size_t total() const { return events_.size(); }

 private:
  struct Episode {
    Sanity kind;
    DroneId id;
    double t, value;   // start, extreme value (deg, N, m/s, m; controller_degraded: its first status)
    std::int64_t ticks;
    std::string detail;
    double limit = 0.0;  // beyond_actuator_limits: body.max_thrust [N]
  };
  struct PerDrone {
    bool airborne = false;
    bool on_ground = true;
    double prev_v_down = 0.0;  // downward speed at the previous tick [m/s]
    std::array<int, kSanityKinds> open{-1, -1, -1, -1, -1, -1, -1};  // index into events_ or -1
    std::int64_t degraded_run = 0;  // consecutive ticks with a status other than ok
  };
  // Opens (or extends) drone i's episode of `kind` when `on`, with `value` (kept if larger); closes it when off.
  void episode(std::size_t i, Sanity kind, bool on, double t, double value, const std::string& detail = "");
  const Scenario& s_;
  Vec3 arena_lo_, arena_hi_;  // W [m]
  std::vector<PerDrone> drones_;
  std::vector<Episode> events_;
};

}  // namespace swarmsim::sim
