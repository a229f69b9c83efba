#pragma once
// Real-time mode (DESIGN 3): every process on the wall clock at the control rate. Sim time t of
// tick k is k / rate; wall time of tick k is t0_wall + t (t0_wall from the orchestrator's start).
//  - plant: at wall t_{k+1} it integrates [t_k, t_{k+1}] with the newest command it holds
//    (a command of tick k that has not arrived by then is a deadline miss: the older one is held,
//    then motors off after command_hold_s), then publishes the states of tick k+1;
//  - agent: on its state of tick k it publishes its error state, feeds every neighbour sample that
//    has arrived into its link models (delivery decided in wall time since t0) and answers;
//  - orchestrator: records what it receives and measures one-hop latencies.
#include <atomic>
#include <functional>

#include <nlohmann/json.hpp>

#include "node_common.hpp"
#include "swarmsim/agent/controller.hpp"
#include "swarmsim/scenario/scenario.hpp"
#include "swarmsim/sim/inbox.hpp"

namespace swarmsim::dds {

int plant_realtime_loop(const Scenario& s, const bus::RunControlMsg& start,
                        bus::Writer<bus::SwarmStateMsg>& state_w, bus::Reader<bus::CommandMsg>& cmd_r,
                        StatusPublisher& status, const std::atomic<bool>& stop);

int agent_realtime_loop(const Scenario& s, std::size_t me, const std::vector<std::size_t>& senders,
                        const bus::RunControlMsg& start, agent::Controller& ctl, sim::Inbox& inbox,
                        bus::Reader<bus::SwarmStateMsg>& state_r, bus::Reader<bus::ErrorStateMsg>& err_r,
                        bus::Writer<bus::ErrorStateMsg>& err_w, bus::Writer<bus::CommandMsg>& cmd_w,
                        bus::Reader<bus::RunControlMsg>& ctl_r, const NodeOptions& o, StatusPublisher& status,
                        const std::atomic<bool>& stop);

// The orchestrator's endpoints and what it knows at t0, handed to the real-time gatherer.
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
sim::RunOutput collect_realtime(const Scenario& s, const CollectorOptions& o, RealtimeInputs& in,
                                const std::function<void()>& check_alive, const std::atomic<bool>& stop);

// Waits for the wall-clock instant `wall_ns` (CLOCK_REALTIME, absolute); false if stop was set.
bool sleep_until_wall(std::int64_t wall_ns, const std::atomic<bool>& stop);

// Median and 99th percentile of a sample (sorted in place); 0 for none.
struct Percentiles {
  double median = 0.0, p99 = 0.0, max = 0.0;
};
Percentiles percentiles(std::vector<double>& v);

}  // namespace swarmsim::dds
