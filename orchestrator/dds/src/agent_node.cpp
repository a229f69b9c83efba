// swarm-agent's loop: one drone's controller (the agent library, unchanged) on the bus.
#include <cstdio>
#include <map>
#include <optional>
#include <set>
#include <thread>

#include "convert.hpp"
#include "edge.hpp"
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
  auto state_r = p.reader<bus::SwarmStateMsg>(with_faults(p.config().qos, s));
  auto err_r = p.reader<bus::ErrorStateMsg>(neighbour_qos(s, o.time_mode));
  auto err_w = p.writer<bus::ErrorStateMsg>(neighbour_qos(s, o.time_mode));
  auto cmd_w = p.writer<bus::CommandMsg>(with_faults(p.config().qos, s));
  auto ctl_r = p.reader<bus::RunControlMsg>();
  std::string why;
  // Readers of this agent's writers: the neighbours and itself, the plant, and in real time the orchestrator
  // (in lockstep it records from the plant's TickRecord instead).
  const int orchestrator = o.time_mode == bus::TimeMode::realtime ? 1 : 0;
  if (!wait_all_matched({{state_r.get(), 1, "SwarmState reader"},
                         {err_r.get(), n, "ErrorState reader"},
                         {err_w.get(), n + orchestrator, "ErrorState writer"},
                         {cmd_w.get(), 1 + orchestrator, "Command writer"}},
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
  Edge edge(s);
  std::set<DroneId> lost;  // neighbours that missed a tick: not waited for again until they are back
  auto lose_neighbour = [&](DroneId from, std::int64_t k, double t, const char* by, Clock::duration silent) {
    lost.insert(from);
    inbox.mark_lost(from);
    char msg[200];
    std::snprintf(msg, sizeof msg, "neighbour_lost id=%d tick=%lld t=%.3f detected_by=%s silent_s=%.3f", from,
                  static_cast<long long>(k), t, by, std::chrono::duration<double>(silent).count());
    status.publish(bus::ProcessState::running, msg);
  };
  std::vector<bus::SwarmStateMsg> states;
  std::vector<bus::ErrorStateMsg> errs;
  const std::int64_t K = sim::tick_count(s);
  int rc = kNodeOk;
  bool running = false;

  const auto lease = lease_of(s);
  std::map<DroneId, Clock::time_point> last_heard;
  auto last_state = Clock::now();
  for (std::size_t j : senders) last_heard[s.drones[j].id] = Clock::now();

  for (std::int64_t k = 0; k < K && rc == kNodeOk; ++k) {
    if (k == o.fault_stall_at_tick) {  // the hung-agent drill: DDS lives on, this loop does not
      while (!stop.load()) std::this_thread::sleep_for(kPollSlice);
      rc = kNodeStopped;
      break;
    }
    // 1. This drone's state of tick k from the plant. The plant may pause (it waits for a lost agent
    //    up to a lease), so only its liveliness says it is gone.
    std::optional<DroneState> x;
    const auto deadline = Clock::now() + (running ? o.tick_timeout : o.discovery_timeout);
    // Liveliness can lapse for a moment on a loaded machine: the plant is lost once it stays lapsed half a lease.
    std::optional<Clock::time_point> lapsed_since;
    auto plant_gone = [&] {
      if (state_r->writers_not_alive() == 0) lapsed_since.reset();
      else if (!lapsed_since) lapsed_since = Clock::now();
      return lapsed_since && Clock::now() - *lapsed_since >= lease / 2;
    };
    while (!x && !stop.load() && Clock::now() < deadline && !plant_gone()) {
      state_r->wait(std::min<Clock::duration>(kPollSlice, lease / 8));
      states.clear();
      state_r->take(states);
      for (const auto& m : states)
        if (edge.pass(m, k))
          if (const bus::DroneStateMsg* d = find_drone(m, id)) x = to_state(*d);
    }
    if (x) last_state = Clock::now();
    if (stop.load()) rc = kNodeStopped;
    if (!x) {
      if (rc == kNodeOk) rc = kNodePeerLost;
      char msg[200];
      std::snprintf(msg, sizeof msg, "plant_lost tick=%lld detected_by=%s silent_s=%.3f lease_s=%g",
                    static_cast<long long>(k), lapsed_since ? "liveliness" : "timeout",
                    std::chrono::duration<double>(Clock::now() - last_state).count(), s.faults.lease_s);
      status.publish(bus::ProcessState::failed, msg);
      break;
    }
    if (!running) {
      running = true;
      status.publish(bus::ProcessState::running);
    }
    const double t = sim::tick_time(s, k);
    // 2. Publish its error state (3.81).
    const ErrorState e = ctl.error_state(*x, t);
    err_w->write(error_msg(id, k, t, e));
    // 3. Every flying neighbour's error state of tick k (reliable, in order). A neighbour whose error
    //    state misses its deadline (half a lease: before the plant's, so one dead agent is the only one
    //    the plant loses) is lost: held at its last sample and not waited for again unless it comes back.
    auto& mine = pending[k];
    auto missing_neighbours = [&] {
      std::size_t missing = 0;
      for (std::size_t j : senders) missing += !mine.count(s.drones[j].id) && !lost.count(s.drones[j].id);
      return missing;
    };
    const auto wait_start = Clock::now();
    const auto err_deadline = wait_start + std::min<Clock::duration>(o.tick_timeout, lease);  // backstop: before the plant's
    for (;;) {
      errs.clear();
      err_r->take(errs);
      const auto now = Clock::now();
      for (const auto& m : errs)
        if (m.id != id && edge.pass(m, k)) {
          pending[m.seq].emplace(m.id, to_error(m));
          last_heard[m.id] = now;
        }
      for (std::int64_t key : err_r->take_silenced()) {
        const auto from = static_cast<DroneId>(key);
        auto h = last_heard.find(from);
        if (h == last_heard.end() || mine.count(from) || lost.count(from) ||
            now - std::max(h->second, wait_start) < lease / 4)
          continue;  // a gap the plant's pause caused, not this neighbour
        lose_neighbour(from, k, t, "deadline", now - h->second);
      }
      const std::size_t missing = missing_neighbours();
      if (missing == 0 || stop.load() || Clock::now() >= err_deadline) break;
      err_r->wait(kPollSlice, missing);  // one wake-up for all of them
    }
    for (std::size_t j : senders) {
      const DroneId from = s.drones[j].id;
      auto it = mine.find(from);
      if (it != mine.end()) {
        inbox.deliver(from, it->second, k, t);
        if (lost.erase(from)) status.publish(bus::ProcessState::running, "neighbour_back id=" + std::to_string(from));
      } else if (!stop.load() && !lost.count(from)) {
        lose_neighbour(from, k, t, "timeout", Clock::now() - last_heard[from]);
      }
    }
    pending.erase(k);
    // 4. The controller, unchanged, and its command.
    const agent::ControlOutput c = ctl.update(*x, inbox.read(t), t);
    cmd_w->write(command_msg(id, k, c, e));
  }
  if (links) *links = inbox.stats_json();
  status.msg().tick = K;
  status.publish(rc == kNodeOk ? bus::ProcessState::done : bus::ProcessState::failed,
                 (rc == kNodeOk ? "ok " : "ended_with_exit_code=" + std::to_string(rc) + " ") + edge.summary());
  if (rc != kNodeStopped) {  // stopped: the orchestrator asked for it and is not waiting for data
    status.flush();
    cmd_w->wait_acknowledged(std::chrono::seconds(2));
    err_w->wait_acknowledged(std::chrono::seconds(2));
  }
  return rc;
}

}  // namespace swarmsim::dds
