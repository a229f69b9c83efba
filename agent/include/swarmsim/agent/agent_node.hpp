#pragma once
// swarm-agent's process: one drone's agent step (agent_step.hpp) on the bus, in lockstep or in real
// time (the tick protocol: docs/ARCHITECTURE.md). Runs over any bus::Participant, so tests run it
// over the memory bus.
#include <atomic>

#include <nlohmann/json.hpp>

#include "swarmsim/bus/bus.hpp"
#include "swarmsim/node/node.hpp"
#include "swarmsim/scenario/scenario.hpp"

namespace swarmsim::agent {

// Drone `id`'s agent. `links` (optional) receives the statistics of its incoming links (links.json
// entries) when the run ends. Returns an exit code of core/exit_codes.hpp.
int run_agent_node(const Scenario& s, DroneId id, bus::Participant& p, const node::NodeOptions& o,
                   const std::atomic<bool>& stop, nlohmann::json* links = nullptr);

}  // namespace swarmsim::agent
