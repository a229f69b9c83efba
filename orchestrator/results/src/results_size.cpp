#include "swarmsim/sim/results_size.hpp"

#include <algorithm>

#include "swarmsim/scenario/load.hpp"
#include "swarmsim/scenario/setup.hpp"

namespace swarmsim::sim {

double link_record_rows(const netem::LinkConfig& c, std::int64_t ticks, double tick_s) {
  const double k = static_cast<double>(ticks);
  const bool every_tick = c.jitter.dist != netem::JitterDist::none || c.drift != 0.0 || c.burst.p_good_to_bad > 0.0 ||
                          c.random_dropouts.rate_hz > 0.0 ||
                          (c.mode == netem::Mode::reliable_fifo && c.service_rate_hz > 0.0) || c.range_m > 0.0;
  if (every_tick) return k;
  double per_tick = 2.0 * c.loss + (c.send_every > 1.0 ? 2.0 / c.send_every : 0.0);
  double rows = 2.0 + 2.0 * static_cast<double>(c.dropouts.size());
  if (c.startup.loss > 0.0) rows += 2.0 * c.startup.loss * c.startup.duration_s / tick_s;
  return std::min(k, rows + std::min(1.0, per_tick) * k);
}

std::vector<FileEstimate> results_bytes_estimate(const Scenario& s, const ResultsFiles& f) {
  std::vector<FileEstimate> out;
  const auto n = static_cast<std::uint64_t>(s.drones.size());
  const auto flying = static_cast<std::uint64_t>(flying_count(s));
  const std::uint64_t links = flying * (flying > 0 ? flying - 1 : 0);
  const std::uint64_t pairs = n * (n > 0 ? n - 1 : 0) / 2;
  auto num = [](std::uint64_t x) { return std::to_string(x); };
  if (f.trajectories) {
    const std::uint64_t every = static_cast<std::uint64_t>(std::max<std::int64_t>(f.trajectory.every, 1));
    const std::uint64_t ticks = (static_cast<std::uint64_t>(tick_count(s)) + every - 1) / every;
    const bool h5 = f.trajectory.format == TrajectoryFormat::hdf5;
    out.push_back({trajectory_file_name(f.trajectory.format), trajectory_bytes_estimate(s, f.trajectory),
                   num(ticks) + " ticks x " + num(n) + " drones x " + num(h5 ? kHdf5RowBytes : kTypicalRowBytes) +
                       " bytes" + (h5 ? " in whole chunks of " + num(kHdf5ChunkRows) + " rows" : "")});
  }
  out.push_back({"links.json", links * kLinksJsonBytesPerLink,
                 num(links) + " links x " + num(kLinksJsonBytesPerLink) + " bytes"});
  out.push_back({"metrics.json", kMetricsBytesBase + pairs * kMetricsBytesPerPair + n * kMetricsBytesPerDrone,
                 num(pairs) + " pairs x " + num(kMetricsBytesPerPair) + " + " + num(n) + " drones x " +
                     num(kMetricsBytesPerDrone) + " bytes"});
  out.push_back({"scenario.yaml", scenario_to_yaml(s).size(), "as run"});
  if (f.link_record) {
    double rows = 1.0;  // the header
    const std::vector<std::size_t> fl = flying_indices(s);
    const std::int64_t ticks = tick_count(s);
    for (std::size_t i : fl)
      for (std::size_t j : fl)
        if (i != j) rows += link_record_rows(s.links.for_link(s.drones[i].id, s.drones[j].id), ticks, tick_s(s));
    const auto r = static_cast<std::uint64_t>(rows);
    out.push_back({"link_record.csv", r * kLinkRecordRowBytes,
                   num(r) + " rows over " + num(links) + " links x " + num(kLinkRecordRowBytes) + " bytes"});
  }
  return out;
}

}  // namespace swarmsim::sim
