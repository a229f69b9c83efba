#pragma once
// The collector in real time: records what it receives of the three per-tick topics and measures
// one-hop latencies (collector_realtime.cpp); the start is run_collector's.
#include <atomic>
#include <functional>

#include <nlohmann/json.hpp>

#include "swarmsim/agent/controller.hpp"
#include "swarmsim/bus/bus.hpp"
#include "swarmsim/core/check.hpp"
#include "swarmsim/dds/collector.hpp"
#include "swarmsim/node/edge.hpp"
#include "swarmsim/scenario/scenario.hpp"
#include "swarmsim/sim/run_output.hpp"

namespace swarmsim::dds {

// The orchestrator's endpoints and what it knows at t0.
struct RealtimeInputs {
  bus::Reader<bus::SwarmStateMsg>& state_r;
  bus::Reader<bus::ErrorStateMsg>& err_r;
  bus::Reader<bus::CommandMsg>& cmd_r;
  bus::Reader<bus::StatusMsg>& status_r;
  bus::Writer<bus::RunControlMsg>& ctl_w;
  bus::RunControlMsg start;
  double discovery_s;
  nlohmann::json events;
};
// `fatal()`: why the run cannot go on (the plant died), or "": the ticks recorded until then are still
// written (sim::RunFailed).
sim::RunOutput collect_realtime(const Scenario& s, const CollectorOptions& o, RealtimeInputs& in,
                                const std::function<std::string()>& fatal, const std::atomic<bool>& stop);

// A command's status as the controller's enum; the edge has refused any other value (node/src/edge.cpp).
inline agent::Status controller_status(const bus::CommandMsg& c) {
  static_assert(static_cast<std::size_t>(node::kCommandStatusCount) == agent::kStatusCount);
  SWARMSIM_DEMAND(c.status >= 0 && c.status < node::kCommandStatusCount);
  return static_cast<agent::Status>(c.status);
}

}  // namespace swarmsim::dds
