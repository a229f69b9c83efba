// swarm-plant's loop: integrates every flying drone and owns sim time.
#include <algorithm>
#include <cstdio>
#include <map>
#include <optional>

#include "convert.hpp"
#include "edge.hpp"
#include "node_common.hpp"
#include "realtime.hpp"
#include "swarmsim/dds/nodes.hpp"
#include "swarmsim/plant/dynamics.hpp"
#include "swarmsim/sim/setup.hpp"

namespace swarmsim::dds {

int flying_count(const Scenario& s) {
  int n = 0;
  for (const DroneSpec& d : s.drones) n += d.kind == DroneKind::flying;
  return n;
}

bus::QosProfile error_state_qos(const Scenario& s, bus::TimeMode mode) {
  if (mode == bus::TimeMode::lockstep) return bus::QosProfile::lockstep();
  const netem::LinkConfig& l = s.links.default_link;
  if (l.preset != "ideal" && l.mode == netem::Mode::best_effort) return bus::QosProfile::udp_like();
  return bus::QosProfile::tcp_like();
}


bus::QosProfile with_faults(bus::QosProfile base, const Scenario& s) {
  base.deadline = base.lease = lease_of(s);
  return base;
}

bus::QosProfile neighbour_qos(const Scenario& s, bus::TimeMode mode) {
  bus::QosProfile q = with_faults(error_state_qos(s, mode), s);
  q.deadline /= 2;
  return q;
}

std::optional<bus::RunControlMsg> wait_run_command(bus::Reader<bus::RunControlMsg>& r, const NodeOptions& o,
                                                   bus::RunCommand command, std::chrono::nanoseconds timeout,
                                                   const std::atomic<bool>& stop) {
  const auto deadline = Clock::now() + timeout;
  std::vector<bus::RunControlMsg> got;
  while (!stop.load() && Clock::now() < deadline) {
    got.clear();
    r.take(got);
    for (const auto& m : got)
      if (m.run_id == o.run_id && m.command == command) return m;
    r.wait(kPollSlice);
  }
  return std::nullopt;
}

int run_plant_node(const Scenario& s, bus::Participant& p, const NodeOptions& o, const std::atomic<bool>& stop) {
  const int n = flying_count(s);
  StatusPublisher status(p, bus::ProcessKind::plant, 0, o.run_id);
  status.publish(bus::ProcessState::starting);
  const bool lockstep = o.time_mode == bus::TimeMode::lockstep;
  auto state_w = p.writer<bus::SwarmStateMsg>(with_faults(p.config().qos, s));
  auto cmd_r = p.reader<bus::CommandMsg>(with_faults(p.config().qos, s));
  auto ctl_r = p.reader<bus::RunControlMsg>();
  auto clock_r = p.reader<bus::ClockMsg>();  // lockstep flow control: the ticks the orchestrator has recorded
  // Lockstep: the orchestrator records from this (one sample per tick); in real time it reads the topics.
  std::unique_ptr<bus::Writer<bus::TickRecordMsg>> record_w;
  if (lockstep) record_w = p.writer<bus::TickRecordMsg>();
  std::vector<MatchGoal> goals{{state_w.get(), lockstep ? n : n + 1, "SwarmState writer"},
                               {cmd_r.get(), n, "Command reader"},
                               {clock_r.get(), 1, "Clock reader"}};
  if (record_w) goals.push_back({record_w.get(), 1, "TickRecord writer"});
  std::string why;
  if (!wait_all_matched(goals, o.discovery_timeout, stop, why)) {
    status.publish(bus::ProcessState::failed, "discovery: " + why);
    status.flush();
    return stop.load() ? kNodeStopped : kNodeDiscoveryTimeout;
  }
  status.publish(bus::ProcessState::ready);
  const auto start = wait_run_command(*ctl_r, o, bus::RunCommand::start, o.discovery_timeout, stop);
  if (!start) {
    status.publish(bus::ProcessState::failed, "no start from the orchestrator");
    status.flush();
    return stop.load() ? kNodeStopped : kNodeDiscoveryTimeout;
  }
  status.publish(bus::ProcessState::running);
  if (o.time_mode == bus::TimeMode::realtime) return plant_realtime_loop(s, *start, *state_w, *cmd_r, status, stop);

  std::vector<std::size_t> flying;
  std::vector<DroneState> x(s.drones.size());
  for (std::size_t i = 0; i < s.drones.size(); ++i)
    if (s.drones[i].kind == DroneKind::flying) {
      flying.push_back(i);
      x[i] = s.drones[i].initial;
    }
  std::vector<Command> last(s.drones.size());
  std::vector<double> missing_since(s.drones.size(), -1.0);
  std::vector<bus::CommandMsg> got;
  std::map<DroneId, std::size_t> index;
  for (std::size_t i : flying) index[s.drones[i].id] = i;
  const std::int64_t K = sim::tick_count(s);
  std::vector<bool> have(s.drones.size()), lost(s.drones.size(), false);
  std::vector<bus::CommandMsg> answer(s.drones.size());  // this tick's commands as received (also for the record)
  int rc = kNodeOk;
  Edge edge(s);
  bool agent_missing = false;  // some tick went on without an agent's command
  std::vector<Clock::time_point> last_heard(s.drones.size(), Clock::now());
  const auto lease = lease_of(s);
  // Declares drone i's agent lost at tick k: an agent_lost event (the collector reads it from the message).
  auto lose = [&](std::size_t i, std::int64_t k, double t, const char* by, Clock::time_point now) {
    lost[i] = true;
    status.publish(bus::ProcessState::running,
                   agent_lost_message(s, s.drones[i].id, k, t, by, std::chrono::duration<double>(now - last_heard[i]).count(),
                                      cmd_r->writers_not_alive()));
  };
  std::int64_t recorded = -1;  // newest tick the orchestrator has recorded
  std::vector<bus::ClockMsg> clocks;
  bus::SwarmStateMsg frame;
  bus::TickRecordMsg record;

  for (std::int64_t k = 0; k < K; ++k) {
    const double t = sim::tick_time(s, k);
    // Never run more than kLockstepWindow ticks ahead of the orchestrator: its readers keep a
    // bounded history (KEEP_LAST), so a stalled orchestrator would otherwise lose samples.
    const auto clock_deadline = Clock::now() + o.tick_timeout;
    while (k - recorded > kLockstepWindow && !stop.load() && Clock::now() < clock_deadline) {
      clocks.clear();
      clock_r->take(clocks);
      for (const auto& c : clocks)
        if (edge.pass(c, k)) recorded = std::max(recorded, c.tick);
      if (k - recorded > kLockstepWindow) clock_r->wait(kPollSlice);
    }
    if (k - recorded > kLockstepWindow && !stop.load()) {
      rc = kNodePeerLost;
      status.publish(bus::ProcessState::failed, "the orchestrator stopped recording at tick " + std::to_string(recorded));
      break;
    }
    frame.tick = k;
    frame.t = t;
    frame.drones.clear();
    for (std::size_t i : flying)
      frame.drones.push_back(to_msg(s.drones[i].id, x[i], plant::resting_on_ground(x[i], last[i], s.drones[i].body)));
    state_w->write(frame);
    const auto published = Clock::now();
    // Lockstep: integrate only with every agent's command of tick k. An agent whose command misses the
    // DDS deadline (faults.lease_s) is lost: never waited for again; it rejoins if its commands come back.
    std::fill(have.begin(), have.end(), false);
    std::size_t count = 0, expected = 0;
    for (std::size_t i : flying) expected += !lost[i];
    // Backstop, on this plant's clock: two leases (the DDS deadline acts after one; docs/FAULTS.md).
    const auto deadline = Clock::now() + std::min<Clock::duration>(o.tick_timeout, 2 * lease);
    while (count < expected && Clock::now() < deadline && !stop.load()) {
      cmd_r->wait(kPollSlice, expected - count);  // one wake-up for all of them
      got.clear();
      cmd_r->take(got);
      const auto now = Clock::now();
      for (const auto& m : got) {
        if (!edge.pass(m, k)) continue;  // garbage, or not this tick
        auto it = index.find(m.id);
        if (it == index.end() || have[it->second]) continue;
        have[it->second] = true;
        answer[it->second] = m;
        last_heard[it->second] = now;
        if (!lost[it->second]) ++count;
        lost[it->second] = false;
      }
      // A miss counts if this agent has left this tick's state unanswered for at least half a lease: a
      // miss can also report a gap this plant caused itself while it waited for an agent already lost.
      for (std::int64_t key : cmd_r->take_silenced()) {
        auto it = index.find(static_cast<DroneId>(key));
        if (it == index.end() || have[it->second] || lost[it->second] ||
            now - std::max(last_heard[it->second], published) < lease / 2)
          continue;
        lose(it->second, k, t, "deadline", now);
        --expected;
      }
    }
    if (stop.load()) {
      rc = kNodeStopped;
      break;
    }
    record.tick = k;
    record.t = t;
    record.drones = frame.drones;
    record.commands.clear();
    for (std::size_t i : flying)
      if (have[i]) record.commands.push_back(answer[i]);
    record_w->write(record);
    for (std::size_t i : flying) {
      if (have[i]) {
        missing_since[i] = -1.0;
        last[i] = sim::limited(s, to_command(answer[i]));
      } else {  // policy: hold the last command for faults.command_hold_s of sim time, then motors off
        if (!lost[i]) lose(i, k, t, "timeout", Clock::now());
        if (missing_since[i] < 0) missing_since[i] = t;
        if (t - missing_since[i] >= s.faults.command_hold_s) last[i] = Command{};
        agent_missing = true;
      }
      x[i] = sim::plant_tick(s, i, x[i], last[i]);
    }
  }
  status.msg().tick = K;
  status.publish(rc == kNodeOk ? bus::ProcessState::done : bus::ProcessState::failed,
                 (rc == kNodeOk ? (agent_missing ? "agents_lost " : "ok ") : "ended_with_exit_code=" + std::to_string(rc) + " ") +
                     edge.summary());
  if (rc == kNodeOk && agent_missing) rc = kNodePeerLost;  // a whole run, with a drone that fell
  if (rc != kNodeStopped) {  // stopped: the orchestrator asked for it and is not waiting for data
    status.flush();
    state_w->wait_acknowledged(std::chrono::seconds(2));
    record_w->wait_acknowledged(std::chrono::seconds(2));
  }
  return rc;
}

}  // namespace swarmsim::dds
