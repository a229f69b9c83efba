#include "swarmsim/agent/agent_step.hpp"

#include <stdexcept>
#include <string>

#include "swarmsim/scenario/setup.hpp"

namespace swarmsim::agent {

namespace {
const DroneSpec& flying_drone(const Scenario& s, std::size_t me) {
  const DroneSpec& d = s.drones.at(me);
  if (!is_flying(d)) throw std::invalid_argument("drone " + std::to_string(d.id) + " is virtual: it has no agent");
  return d;
}
}  // namespace

AgentStep::AgentStep(const Scenario& s, std::size_t me)
    : controller_(controller_config(s, flying_drone(s, me))), inbox_(s, me) {
  for (std::size_t j : flying_indices(s))
    if (j != me) senders_.push_back(j);
}

}  // namespace swarmsim::agent
