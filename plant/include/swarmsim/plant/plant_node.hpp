#pragma once
// swarm-plant's process: the plant step (plant_step.hpp) on the bus, owning sim time in lockstep and
// following the wall clock in real time (the tick protocol: docs/ARCHITECTURE.md). Runs over any
// bus::Participant, so tests run it over the memory bus.
#include <atomic>

#include "swarmsim/bus/bus.hpp"
#include "swarmsim/node/node.hpp"
#include "swarmsim/scenario/scenario.hpp"

namespace swarmsim::plant {

// Returns an exit code of core/exit_codes.hpp: ok, peer lost (an agent was lost: its drone fell under
// the policy, the run went on), discovery timeout, interrupted, failed.
int run_plant_node(const Scenario& s, bus::Participant& p, const node::NodeOptions& o, const std::atomic<bool>& stop);

}  // namespace swarmsim::plant
