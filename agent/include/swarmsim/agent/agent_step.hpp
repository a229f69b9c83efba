#pragma once
// One agent's work for one control tick, the same in every harness (inproc, lockstep, real time):
// publish its error state (3.81), take its neighbours' samples into its seeded links, read them and
// run the law. Pure: the harness says when (sim or wall time) and what arrived.
#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "swarmsim/agent/controller.hpp"
#include "swarmsim/agent/inbox.hpp"
#include "swarmsim/scenario/scenario.hpp"

namespace swarmsim::agent {

class AgentStep {
 public:
  // Drone s.drones[me] (flying): its controller and its inbox, the links prerolled.
  AgentStep(const Scenario& s, std::size_t me);

  DroneId id() const { return controller_.config().id; }
  // Flying neighbours, as indices into s.drones (scenario order): the senders it hears.
  const std::vector<std::size_t>& senders() const { return senders_; }

  // (3.81): what this agent sends at time t from its state x.
  ErrorState error_state(const DroneState& x, double t) const { return controller_.error_state(x, t); }
  // Neighbour `from`'s sample of its tick `seq`, sent at t_send, into the link from -> this agent.
  void receive(DroneId from, const ErrorState& e, std::int64_t seq, double t_send) { inbox_.deliver(from, e, seq, t_send); }
  // Neighbour `from` stopped answering: read as its last sample from now on (docs/FAULTS.md).
  void mark_lost(DroneId from) { inbox_.mark_lost(from); }
  // The law at time t with what the links deliver by t_links (sim time; real time: wall time since t0).
  ControlOutput command(const DroneState& x, double t, double t_links) {
    return controller_.update(x, inbox_.read(t_links), t);
  }

  Controller& controller() { return controller_; }
  const Inbox& inbox() const { return inbox_; }
  // links.json entries of its incoming links.
  nlohmann::json link_stats() const { return inbox_.stats_json(); }

 private:
  Controller controller_;
  Inbox inbox_;
  std::vector<std::size_t> senders_;
};

}  // namespace swarmsim::agent
