#pragma once
// What one control tick produced, for every drone: the unit that results are made of, whichever
// backend ran it (inproc fills it directly; dds gathers it from the bus).
#include <cstdint>
#include <vector>

#include "swarmsim/agent/controller.hpp"
#include "swarmsim/core/types.hpp"
#include "swarmsim/scenario/scenario.hpp"

namespace swarmsim::sim {

struct DroneTick {
  DroneId id = 0;
  bool is_virtual = false;
  DroneState x;          // true state at t (W, B)
  Command u;             // what the plant integrated with over [t, t + tick) (the answer to x, after the actuator policy)
  ErrorState e;          // (3.81) at t, as published
  agent::Status status = agent::Status::ok;
};

struct TickFrame {
  std::int64_t k = 0;  // tick index
  double t = 0.0;      // sim time [s]
  std::vector<DroneTick> drones;  // scenario order
};

// A frame with every drone's id and kind filled in (scenario order), states at their defaults.
TickFrame empty_frame(const Scenario& s);

}  // namespace swarmsim::sim
