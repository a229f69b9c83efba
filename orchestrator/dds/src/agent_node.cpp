// swarm-agent's loop: one drone's controller (the agent library, unchanged) on the bus.
#include <map>
#include <optional>
#include <set>

#include "convert.hpp"
#include "node_common.hpp"
#include "realtime.hpp"
#include "swarmsim/dds/nodes.hpp"
#include "swarmsim/sim/inbox.hpp"
#include "swarmsim/sim/setup.hpp"

namespace swarmsim::dds {

int run_agent_node(const Scenario& s, DroneId id, bus::Participant& p, const NodeOptions& o,
                   const std::atomic<bool>& stop, nlohmann::json* links) {
  const std::size_t me = sim::drone_index(s, id);
  if (s.drones[me].kind != DroneKind::flying)
    throw std::invalid_argument("drone " + std::to_string(id) + " is virtual: it has no agent");
  const int n = flying_count(s);
  StatusPublisher status(p, bus::ProcessKind::agent, id, o.run_id);
  status.publish(bus::ProcessState::starting);
  auto state_r = p.reader<bus::SwarmStateMsg>();
  auto err_r = p.reader<bus::ErrorStateMsg>(error_state_qos(s, o.time_mode));
  auto err_w = p.writer<bus::ErrorStateMsg>(error_state_qos(s, o.time_mode));
  auto cmd_w = p.writer<bus::CommandMsg>();
  auto ctl_r = p.reader<bus::RunControlMsg>();
  std::string why;
  if (!wait_all_matched({{state_r.get(), 1, "SwarmState reader"},
                         {err_r.get(), n, "ErrorState reader"},
                         {err_w.get(), n + 1, "ErrorState writer"},
                         {cmd_w.get(), 2, "Command writer"}},
                        o.discovery_timeout, stop, why)) {
    status.publish(bus::ProcessState::failed, "discovery: " + why);
    status.flush();
    return stop.load() ? kNodeStopped : kNodeDiscoveryTimeout;
  }
  status.publish(bus::ProcessState::ready);

  agent::Controller ctl(sim::controller_config(s, s.drones[me]));
  sim::Inbox inbox(s, me);
  std::vector<std::size_t> senders;  // flying neighbours, scenario order
  for (std::size_t j = 0; j < s.drones.size(); ++j)
    if (j != me && s.drones[j].kind == DroneKind::flying) {
      senders.push_back(j);
      inbox.preroll(s.drones[j].id, sim::resting_error_state(s, j));
    }
  if (o.time_mode == bus::TimeMode::realtime) {
    const auto start = wait_run_command(*ctl_r, o, bus::RunCommand::start, o.discovery_timeout, stop);
    if (!start) {
      status.publish(bus::ProcessState::failed, "no start from the orchestrator");
      status.flush();
      return stop.load() ? kNodeStopped : kNodeDiscoveryTimeout;
    }
    const int rc = agent_realtime_loop(s, me, senders, *start, ctl, inbox, *state_r, *err_r, *err_w, *cmd_w,
                                       *ctl_r, o, status, stop);
    if (links) *links = inbox.stats_json();
    return rc;
  }
  std::map<std::int64_t, std::map<DroneId, ErrorState>> pending;  // error states by tick, then sender
  std::set<DroneId> lost;  // neighbours that missed a tick: not waited for again until they are back
  std::vector<bus::SwarmStateMsg> states;
  std::vector<bus::ErrorStateMsg> errs;
  const std::int64_t K = sim::tick_count(s);
  int rc = kNodeOk;
  bool running = false;

  for (std::int64_t k = 0; k < K && rc == kNodeOk; ++k) {
    // 1. This drone's state of tick k from the plant.
    std::optional<DroneState> x;
    const auto deadline = Clock::now() + (running ? o.tick_timeout : o.discovery_timeout);
    while (!x && !stop.load() && Clock::now() < deadline) {
      state_r->wait(kPollSlice);
      states.clear();
      state_r->take(states);
      for (const auto& m : states)
        if (m.tick == k)
          if (const bus::DroneStateMsg* d = find_drone(m, id)) x = to_state(*d);
    }
    if (stop.load()) rc = kNodeStopped;
    if (!x) {
      if (rc == kNodeOk) rc = kNodePeerLost;
      status.publish(bus::ProcessState::failed, "no state of tick " + std::to_string(k) + " from the plant");
      break;
    }
    if (!running) {
      running = true;
      status.publish(bus::ProcessState::running);
    }
    const double t = sim::tick_time(s, k);
    // 2. Publish its error state (3.81).
    err_w->write(error_msg(id, k, t, ctl.error_state(*x, t)));
    // 3. Every flying neighbour's error state of tick k (reliable, in order).
    auto& mine = pending[k];
    auto waiting = [&] {
      for (std::size_t j : senders)
        if (!mine.count(s.drones[j].id) && !lost.count(s.drones[j].id)) return true;
      return false;
    };
    const auto err_deadline = Clock::now() + o.tick_timeout;
    for (;;) {
      errs.clear();
      err_r->take(errs);
      for (const auto& m : errs)
        if (m.id != id && m.seq >= k) pending[m.seq].emplace(m.id, to_error(m));
      if (!waiting() || stop.load() || Clock::now() >= err_deadline) break;
      err_r->wait(kPollSlice);
    }
    for (std::size_t j : senders) {
      const DroneId from = s.drones[j].id;
      auto it = mine.find(from);
      if (it != mine.end()) {
        inbox.deliver(from, it->second, k, t);
        lost.erase(from);
      } else if (!stop.load() && lost.insert(from).second) {
        status.publish(bus::ProcessState::running,
                       "neighbour_lost id=" + std::to_string(from) + " t=" + std::to_string(t));
      }
    }
    pending.erase(k);
    // 4. The controller, unchanged, and its command.
    const agent::ControlOutput c = ctl.update(*x, inbox.read(t), t);
    cmd_w->write(command_msg(id, k, c));
  }
  if (links) *links = inbox.stats_json();
  status.msg().tick = K;
  status.publish(rc == kNodeOk ? bus::ProcessState::done : bus::ProcessState::failed,
                 rc == kNodeOk ? "" : "ended with exit code " + std::to_string(rc));
  if (rc != kNodeStopped) {  // stopped: the orchestrator asked for it and is not waiting for data
    status.flush();
    cmd_w->wait_acknowledged(std::chrono::seconds(2));
    err_w->wait_acknowledged(std::chrono::seconds(2));
  }
  return rc;
}

}  // namespace swarmsim::dds
