#pragma once
// The plant process's two loops around one PlantStep: lockstep (plant_node.cpp) and real time
// (plant_realtime.cpp); they differ only in how they wait and which clock they read.
#include <atomic>
#include <map>
#include <string>

#include "swarmsim/bus/bus.hpp"
#include "swarmsim/node/node.hpp"
#include "swarmsim/node/status.hpp"
#include "swarmsim/scenario/scenario.hpp"

namespace swarmsim::plant {

// The endpoints both loops use.
struct PlantEndpoints {
  bus::Writer<bus::SwarmStateMsg>& state_w;
  bus::Reader<bus::CommandMsg>& cmd_r;
  node::StatusPublisher& status;
};

int plant_realtime_loop(const Scenario& s, const bus::RunControlMsg& start, PlantEndpoints& io,
                        const std::atomic<bool>& stop);

// The agent_lost event's words for people.
std::string lost_message(const Scenario& s, DroneId id, std::int64_t k, bus::Detection by);

// id -> index into s.drones, for the flying drones.
std::map<DroneId, std::size_t> flying_index(const Scenario& s);

}  // namespace swarmsim::plant
