#pragma once
// A scenario's `expect:` section (docs/SCENARIO.md): what a run of it must show, checked after the
// run by `swarm run` and `swarm test` against metrics.json (its `verdict`) and links.json (docs/RESULTS.md).
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "swarmsim/core/types.hpp"

namespace swarmsim {

// The values of metrics.json verdict.status, in its order of precedence (last: none).
inline const std::vector<std::string>& verdict_status_names() {
  static const std::vector<std::string> n{"failed", "incomplete", "unphysical", "collided", "ok"};
  return n;
}

// The sanity counts an expectation may bound: the verdict's sums and each kind of metrics.json sanity.
inline const std::vector<std::string>& sanity_count_names() {
  static const std::vector<std::string> n{
      "left_physics",            // verdict: flip + non_finite_state + ground_strike + left_arena
      "beyond_actuator_limits",  // verdict: thrust demand beyond the body's bound
      "controller_degraded",     // verdict
      "flip", "non_finite_state", "ground_strike", "left_arena", "ground_contact",  // sanity.counts
  };
  return n;
}

// The per-link figures of links.json an expectation may bound: its numeric fields by their path,
// and two ratios of them.
inline const std::vector<std::string>& link_stat_names() {
  static const std::vector<std::string> n{
      "sent", "delivered", "lost", "retransmissions", "late", "superseded", "rejected",
      "reads.total", "reads.fresh", "reads.stale", "reads.no_data",
      "latency_s.min", "latency_s.median", "latency_s.p99", "latency_s.max",
      "longest_outage_s", "age_used_s.median", "age_used_s.max",
      "delivered_fraction",  // delivered / sent
      "lost_fraction",       // lost / sent
  };
  return n;
}

struct PairExpect {
  DroneId a = 0, b = 0;
  double min_distance_at_least_m = 0.0;  // min over the run of d_ab [m]
  bool operator==(const PairExpect&) const = default;
};

// One link figure within bounds, for link from -> to, or for every directed link between flying drones if `every`.
struct LinkExpect {
  bool every = true;
  DroneId from = 0, to = 0;
  std::string stat;                 // one of link_stat_names()
  std::optional<double> at_least, at_most;
  bool operator==(const LinkExpect&) const = default;
};

// Bounds on the figures of one flying drone's metrics.json `drones` entry (every flying drone's when
// it is the section's own, one drone's in `drones:`). Axes x, y, z of the formation frame F.
struct DroneExpect {
  DroneId id = 0;                                        // in `drones:` only
  std::optional<double> final_position_error_below_m;    // |p_e| at the last tick < it [m]
  std::array<std::optional<double>, 3> first_reach_at_most_s;   // first_reach_time per axis <= it [s]
  std::array<std::optional<double>, 3> rms_modified_at_most_m;  // (4.15) per axis <= it [m]
  std::optional<double> max_tilt_at_most_deg;            // max tilt over the run <= it [deg]
  std::optional<std::array<double, 2>> thrust_within_N;  // thrust_range_N inside [lo, hi] [N]
  bool empty() const {
    return !final_position_error_below_m && !first_reach_at_most_s[0] && !first_reach_at_most_s[1] &&
           !first_reach_at_most_s[2] && !rms_modified_at_most_m[0] && !rms_modified_at_most_m[1] &&
           !rms_modified_at_most_m[2] && !max_tilt_at_most_deg && !thrust_within_N;
  }
  bool operator==(const DroneExpect&) const = default;
};

struct Expectations {
  std::optional<bool> collision;                    // true: some pair came closer than 2 r; false: none did
  std::optional<double> min_distance_at_least_m;    // over all pairs and ticks [m]
  std::vector<PairExpect> pairs;
  DroneExpect every_drone;                          // every flying drone (its id unused)
  std::vector<DroneExpect> drones;                  // one drone each
  std::map<std::string, std::int64_t> sanity_at_most;  // name of sanity_count_names() -> largest count
  std::optional<bool> whole;                        // verdict.whole is it (default: a run not whole fails)
  std::vector<std::string> status;                  // verdict.status is one of them
  std::vector<LinkExpect> links;
  bool empty() const {
    return !collision && !min_distance_at_least_m && pairs.empty() && every_drone.empty() && drones.empty() &&
           sanity_at_most.empty() && !whole && status.empty() && links.empty();
  }
  bool operator==(const Expectations&) const = default;
};

}  // namespace swarmsim
