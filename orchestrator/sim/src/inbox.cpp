#include "swarmsim/sim/inbox.hpp"

#include <stdexcept>
#include <string>

#include "swarmsim/sim/setup.hpp"

namespace swarmsim::sim {

Inbox::Inbox(const Scenario& s, std::size_t receiver_index) : receiver_(s.drones.at(receiver_index).id) {
  for (const DroneSpec& d : s.drones) {
    if (d.id == receiver_) continue;
    Incoming in{d.id, d.kind == DroneKind::virtual_drone, nullptr};
    if (!in.is_virtual) {
      in.link = std::make_unique<netem::Link>(s.links.for_link(d.id, receiver_),
                                              netem::derive_seed(s.seed, d.id, receiver_), tick_s(s));
    }
    incoming_.push_back(std::move(in));
    agent::NeighbourView v;
    v.id = d.id;
    v.p_jr_F = d.p_r_F;
    views_.push_back(v);
    readings_.push_back(netem::Reading{});
  }
}

Inbox::Incoming& Inbox::incoming(DroneId from) {
  for (Incoming& in : incoming_)
    if (in.from == from) return in;
  throw std::out_of_range("drone " + std::to_string(receiver_) + " has no incoming link from " + std::to_string(from));
}

void Inbox::preroll(DroneId from, const ErrorState& resting) {
  Incoming& in = incoming(from);
  if (in.link) in.link->preroll(netem::Sample{resting, -1, 0.0});
}

void Inbox::deliver(DroneId from, const ErrorState& e, std::int64_t seq, double t_send) {
  Incoming& in = incoming(from);
  if (in.link) in.link->send(netem::Sample{e, seq, t_send});
}

const std::vector<agent::NeighbourView>& Inbox::read(double t) {
  for (std::size_t j = 0; j < incoming_.size(); ++j) {
    Incoming& in = incoming_[j];
    if (!in.link) continue;  // virtual: p_je = v_je = 0 forever
    readings_[j] = in.link->read(t);
    views_[j].p_je_F = readings_[j].value.p_e_F;
    views_[j].v_je_F = readings_[j].value.v_e_F;
  }
  return views_;
}

nlohmann::json Inbox::stats_json() const {
  nlohmann::json out = nlohmann::json::array();
  for (const Incoming& in : incoming_) {
    if (!in.link) continue;
    nlohmann::json j = netem::to_json(in.link->stats());
    j["from"] = in.from;
    j["to"] = receiver_;
    out.push_back(j);
  }
  return out;
}

}  // namespace swarmsim::sim
