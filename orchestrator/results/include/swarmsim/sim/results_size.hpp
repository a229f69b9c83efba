#pragma once
// How many bytes a run's results directory will take, file by file, before the run (the pre-run disk
// check of `swarm run`, docs/RESULTS.md): every file it writes, from the scenario alone.
#include <cstdint>
#include <string>
#include <vector>

#include "swarmsim/scenario/scenario.hpp"
#include "swarmsim/sim/trajectory_csv.hpp"

namespace swarmsim::sim {

// Bytes per entry, rounded up from a run of 60 point masses over thesis-udp (docs/RESULTS.md, "Before
// anything runs"): links.json 539-587 bytes a link; metrics.json 98 a pair's minimum distance and 120
// a collision episode (one per pair counted: that run had one per pair), 723 a drone; link_record.csv
// 37 a row.
inline constexpr std::uint64_t kLinksJsonBytesPerLink = 700;
inline constexpr std::uint64_t kMetricsBytesPerPair = 280;
inline constexpr std::uint64_t kMetricsBytesPerDrone = 1000;
inline constexpr std::uint64_t kMetricsBytesBase = 8192;  // the rest of metrics.json
inline constexpr std::uint64_t kLinkRecordRowBytes = 40;

struct ResultsFiles {
  bool trajectories = true;
  TrajectoryOptions trajectory;
  bool link_record = false;
};

struct FileEstimate {
  std::string name;     // trajectories.csv, links.json, ...
  std::uint64_t bytes;
  std::string how;      // "2000 ticks x 2 drones x 500 bytes"
};

// One entry per file the run writes (scenario.yaml exactly; the others estimated as above).
std::vector<FileEstimate> results_bytes_estimate(const Scenario& s, const ResultsFiles& f);

// link_record.csv rows of one directed link over `ticks` ticks: one row per tick when its reading can
// change every tick (jitter, drift, bursts, random dropouts, a reliable link's service rate, range),
// else two per lost or skipped (send_every) sample, two per scheduled dropout, two to start.
double link_record_rows(const netem::LinkConfig& c, std::int64_t ticks, double tick_s);

}  // namespace swarmsim::sim
