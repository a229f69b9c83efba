#pragma once
// What `swarm run` adds to a finished run's metrics.json: results_dir, sane, run_status (docs/RESULTS.md).
#include <string>

#include <nlohmann/json.hpp>

namespace swarmsim::cli {

// A peer some process stopped waiting for: the plant's agent_lost, or an agent's neighbour_lost (that
// agent read the neighbour as its last sample from then on: the run is no longer the one inproc computes).
inline bool lost_event(const nlohmann::json& ev) {
  const std::string e = ev.value("event", "");
  return e == "agent_lost" || e == "neighbour_lost";
}

inline void set_run_status(nlohmann::json& metrics, const std::string& results_dir) {
  metrics["results_dir"] = results_dir;
  const bool sane = metrics["sanity"]["events"].empty();
  metrics["sane"] = sane;
  metrics["run_status"] = sane ? "complete" : "unphysical";
  for (const auto& ev : metrics.value("events", nlohmann::json::array()))
    if (lost_event(ev)) metrics["run_status"] = "agent_lost";
}

}  // namespace swarmsim::cli
