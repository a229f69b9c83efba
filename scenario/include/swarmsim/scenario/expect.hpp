#pragma once
// A scenario's `expect:` section (docs/SCENARIO.md): what a run of it must show, checked after the
// run by `swarm run` and `swarm test` against metrics.json and links.json (docs/RESULTS.md).
#include <optional>
#include <string>
#include <vector>

#include "swarmsim/core/types.hpp"

namespace swarmsim {

// The values of metrics.json verdict.status (docs/RESULTS.md, the verdict).
inline const std::vector<std::string>& run_status_names() {
  static const std::vector<std::string> n{"ok", "collided", "unphysical", "incomplete", "failed"};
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

// One link figure within bounds, for link from -> to, or for every link if `every`.
struct LinkExpect {
  bool every = true;
  DroneId from = 0, to = 0;
  std::string stat;                 // one of link_stat_names()
  std::optional<double> at_least, at_most;
  bool operator==(const LinkExpect&) const = default;
};

struct Expectations {
  std::optional<bool> collision;                    // true: some pair came closer than 2 r; false: none did
  std::optional<double> min_distance_at_least_m;    // over all pairs and ticks [m]
  std::vector<PairExpect> pairs;
  std::optional<double> final_position_error_below_m;  // every flying drone's |rho - rho_r| at the last tick [m]
  std::optional<bool> sane;                         // true: no sanity event; false: at least one
  std::optional<std::string> run_status;            // one of run_status_names()
  std::vector<LinkExpect> links;
  bool empty() const {
    return !collision && !min_distance_at_least_m && pairs.empty() && !final_position_error_below_m && !sane &&
           !run_status && links.empty();
  }
  bool operator==(const Expectations&) const = default;
};

}  // namespace swarmsim
