#pragma once
// What `swarm run` adds to a finished run's metrics.json: results_dir, sane, run_status (docs/RESULTS.md).
#include <string>

#include <nlohmann/json.hpp>

namespace swarmsim::cli {

inline void set_run_status(nlohmann::json& metrics, const std::string& results_dir) {
  metrics["results_dir"] = results_dir;
  const bool sane = metrics["sanity"]["events"].empty();
  metrics["sane"] = sane;
  metrics["run_status"] = sane ? "complete" : "unphysical";
  for (const auto& ev : metrics.value("events", nlohmann::json::array()))
    if (ev.value("event", "") == "agent_lost") metrics["run_status"] = "agent_lost";
}

}  // namespace swarmsim::cli
