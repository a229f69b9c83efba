#include "swarmsim/sim/frame.hpp"

#include "swarmsim/scenario/setup.hpp"

namespace swarmsim::sim {

TickFrame empty_frame(const Scenario& s) {
  TickFrame f;
  for (const DroneSpec& d : s.drones) {
    DroneTick t;
    t.id = d.id;
    t.is_virtual = !is_flying(d);
    t.e.id = d.id;
    f.drones.push_back(t);
  }
  return f;
}

}  // namespace swarmsim::sim
