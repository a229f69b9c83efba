#include "swarmsim/agent/inbox.hpp"

#include <stdexcept>
#include <string>

#include "swarmsim/scenario/setup.hpp"

namespace swarmsim::agent {

Inbox::Inbox(const Scenario& s, std::size_t receiver_index) : receiver_(s.drones.at(receiver_index).id) {
  for (std::size_t j = 0; j < s.drones.size(); ++j) {
    const DroneSpec& d = s.drones[j];
    if (j == receiver_index) continue;
    Incoming in{d.id, !is_flying(d), nullptr, false, ErrorState{}, s.agents.for_drone(d.id).start.init_s};
    if (!in.is_virtual) {
      in.link = std::make_unique<netem::Link>(s.links.for_link(d.id, receiver_),
                                              netem::derive_seed(s.seed, d.id, receiver_), tick_s(s));
      in.link->preroll(resting_error_state(s, j));  // the links ran before t = 0
    }
    incoming_.push_back(std::move(in));
    NeighbourView v;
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

void Inbox::deliver(DroneId from, const ErrorState& e, std::int64_t seq, double t_send) {
  Incoming& in = incoming(from);
  if (t_send < in.init_s) return;  // the sender's process is not up yet: nothing on the link
  if (in.link) in.link->send(netem::Sample{e, seq, t_send});
}

void Inbox::mark_lost(DroneId from) { incoming(from).lost = true; }

const std::vector<NeighbourView>& Inbox::read(double t) {
  for (std::size_t j = 0; j < incoming_.size(); ++j) {
    Incoming& in = incoming_[j];
    if (!in.link) continue;  // virtual: p_je = v_je = 0 forever
    readings_[j] = in.link->read(t);
    if (readings_[j].fresh) in.last_read = readings_[j].value;
    const ErrorState& e = in.lost ? in.last_read : readings_[j].value;
    views_[j].p_je_F = e.p_e_F;
    views_[j].v_je_F = e.v_e_F;
  }
  return views_;
}

nlohmann::json Inbox::stats_json() const {
  nlohmann::json out = nlohmann::json::array();
  for (const Incoming& in : incoming_) {
    if (!in.link) continue;
    const netem::LinkStats st = in.link->stats();
    out.push_back({{"from", in.from},
                   {"to", receiver_},
                   {"preset", in.link->config().preset},
                   {"mode", std::string(netem::to_string(in.link->config().mode))},
                   {"stale", std::string(netem::to_string(in.link->config().stale))},
                   {"sent", st.sent},
                   {"delivered", st.delivered},
                   {"lost", st.lost},
                   {"retransmissions", st.retransmissions},
                   {"late", st.late},
                   {"superseded", st.superseded},
                   {"rejected", st.rejected},
                   {"reads", {{"total", st.reads}, {"fresh", st.fresh_reads}, {"stale", st.stale_reads},
                              {"no_data", st.no_data_reads}}},
                   {"latency_s", {{"min", st.latency_min_s}, {"median", st.latency_median_s},
                                  {"p99", st.latency_p99_s}, {"max", st.latency_max_s}}},
                   {"longest_outage_s", st.longest_outage_s},
                   {"age_used_s", {{"median", st.age_median_s}, {"max", st.age_max_s}}}});
  }
  return out;
}

}  // namespace swarmsim::agent
