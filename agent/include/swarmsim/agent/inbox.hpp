#pragma once
// What one receiving agent reads of its neighbours: a seeded link model per incoming directed
// link j -> i, applied at the receiver in sim time (so inproc and dds lockstep deliver alike).
// Virtual drones sit at their reference: they are known to all and send nothing (p_je = v_je = 0).
// The links ran while the drones sat on the ground: each is prerolled with its sender's resting
// error state (scenario/setup.hpp) when the inbox is made.
#include <memory>
#include <vector>

#include <nlohmann/json.hpp>

#include "swarmsim/agent/position_law.hpp"
#include "swarmsim/netem/link.hpp"
#include "swarmsim/scenario/scenario.hpp"

namespace swarmsim::agent {

class Inbox {
 public:
  Inbox(const Scenario& s, std::size_t receiver_index);

  // Sender `from`'s sample of tick `seq`, sent at t_send (call once per sender tick, in order).
  // Before the sender's process is initiated (agents.*.start.init) its link carries nothing.
  void deliver(DroneId from, const ErrorState& e, std::int64_t seq, double t_send);
  // Sender `from`'s agent stopped answering (dds: deadline/liveliness): from now on it is read as its
  // last sample read, whatever the link's stale policy says — the drone is still there (docs/FAULTS.md).
  void mark_lost(DroneId from);
  // Neighbour views at the receiver's tick t, in scenario order without the receiver.
  const std::vector<NeighbourView>& read(double t);
  // The readings behind the last read(), same order (age, freshness).
  const std::vector<netem::Reading>& readings() const { return readings_; }
  // Incoming link j of readings(): its sender, and its link (null for a virtual sender).
  DroneId sender(std::size_t j) const { return incoming_[j].from; }
  const netem::Link* link(std::size_t j) const { return incoming_[j].link.get(); }
  DroneId receiver() const { return receiver_; }

  // links.json entries of the incoming links.
  nlohmann::json stats_json() const;

 private:
  struct Incoming {
    DroneId from;
    bool is_virtual;
    std::unique_ptr<netem::Link> link;  // null for a virtual sender
    bool lost = false;
    ErrorState last_read;               // value of the newest fresh reading
    double init_s = 0.0;                // the sender's start.init: nothing sent before [s]
  };
  Incoming& incoming(DroneId from);
  DroneId receiver_;
  std::vector<Incoming> incoming_;
  std::vector<NeighbourView> views_;
  std::vector<netem::Reading> readings_;
};

}  // namespace swarmsim::agent
