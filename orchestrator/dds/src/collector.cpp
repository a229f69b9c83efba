// The orchestrator's side of a dds run: synchronised start, then every tick's states, error
// states and commands gathered into the same frames, metrics and files as run_inproc. Lockstep: from
// the plant's one TickRecord per tick; real time: from the three topics themselves (realtime.cpp).
#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>

#include "convert.hpp"
#include "edge.hpp"
#include "node_common.hpp"
#include "realtime.hpp"
#include "swarmsim/dds/nodes.hpp"
#include "swarmsim/sim/inbox.hpp"
#include "swarmsim/sim/metrics.hpp"
#include "swarmsim/sim/setup.hpp"
#include "swarmsim/sim/trajectory_csv.hpp"

namespace swarmsim::dds {

namespace {

// {"non_finite": 0, ...} from the "rejected_REASON=N" words of a Status message (Edge::summary).
nlohmann::json rejected_counts(const std::string& message) {
  nlohmann::json counts = nlohmann::json::object();
  const nlohmann::json event = parse_event(message);  // named: items() does not keep a temporary alive
  for (const auto& [k, v] : event.items())
    if (k.rfind("rejected_", 0) == 0) counts[k.substr(9)] = v;
  return counts;
}

std::string key(bus::ProcessKind k, std::int32_t id) { return std::string(bus::to_string(k)) + " " + std::to_string(id); }

}  // namespace

sim::RunOutput run_collector(const Scenario& s, bus::Participant& p, const CollectorOptions& o,
                             const std::atomic<bool>& stop) {
  const auto wall0 = Clock::now();
  const std::size_t N = s.drones.size();
  const int n = flying_count(s);
  auto log = [&](const std::string& line) {
    if (o.log) o.log(line);
  };
  bool running = false;
  std::string fatal;  // why the run cannot go on (a process died)
  auto next_peer_check = Clock::now();
  auto check_alive = [&] {
    if (stop.load()) throw sim::Interrupted();
    if (o.peers_alive && fatal.empty() && Clock::now() >= next_peer_check) {  // a wait4 per child: not every sample
      fatal = o.peers_alive(running);
      next_peer_check = Clock::now() + kPeerCheckPeriod;
    }
    if (!fatal.empty() && !running) throw std::runtime_error(fatal);
  };
  auto status_r = p.reader<bus::StatusMsg>();
  auto ctl_w = p.writer<bus::RunControlMsg>();
  // SwarmState and TickRecord are keyless: every writer on the domain shares this reader's one history, so
  // keep far more than the plant's lead (kLockstepWindow) that a stray writer could not push a tick out of it.
  bus::QosProfile keyless_qos = p.config().qos;
  keyless_qos.depth = 1024;
  // Lockstep reads only the plant's records (one sample per tick, not 2N + 1); real time the topics themselves.
  const bool lockstep = o.node.time_mode == bus::TimeMode::lockstep;
  std::unique_ptr<bus::Reader<bus::TickRecordMsg>> record_r;
  std::unique_ptr<bus::Reader<bus::SwarmStateMsg>> state_r;
  std::unique_ptr<bus::Reader<bus::ErrorStateMsg>> err_r;
  std::unique_ptr<bus::Reader<bus::CommandMsg>> cmd_r;
  if (lockstep) {
    record_r = p.reader<bus::TickRecordMsg>(keyless_qos);
  } else {
    state_r = p.reader<bus::SwarmStateMsg>(keyless_qos);
    err_r = p.reader<bus::ErrorStateMsg>(error_state_qos(s, o.node.time_mode));
    cmd_r = p.reader<bus::CommandMsg>();
  }
  auto clock_w = p.writer<bus::ClockMsg>();  // acknowledges recorded ticks to the plant (lockstep)

  // 1. Synchronised start: every node ready (its own endpoints matched) and ours matched.
  std::set<std::string> expected{key(bus::ProcessKind::plant, 0)};
  for (const DroneSpec& d : s.drones)
    if (d.kind == DroneKind::flying) expected.insert(key(bus::ProcessKind::agent, d.id));
  std::set<std::string> ready;
  std::map<DroneId, std::int64_t> lost_from;  // the plant's agent_lost events: drone -> first tick without it
  std::set<std::string> failed;  // processes that reported failed
  nlohmann::json rejected = nlohmann::json::object();  // samples each process dropped at its edge, by reason
  std::uint64_t unknown_statuses = 0;
  std::map<std::string, bus::StatusMsg> claimed;  // the first Status of each process of the run
  Edge edge(s);
  std::vector<bus::StatusMsg> statuses;
  nlohmann::json events = nlohmann::json::array();
  auto take_statuses = [&] {
    statuses.clear();
    status_r->take(statuses);
    for (const auto& m : statuses) {
      if (m.run_id != o.node.run_id) continue;
      const std::string who = key(m.kind, m.id);
      if (!expected.count(who)) {  // no such process in this run
        ++unknown_statuses;
        continue;
      }
      // Two processes claiming one drone (or the plant): refused, naming both.
      auto [first, fresh] = claimed.emplace(who, m);
      if (!fresh && first->second.participant_guid != m.participant_guid) {
        const std::string why = "duplicate " + who + ": pid " + std::to_string(first->second.pid) + " (participant " +
                                first->second.participant_guid + ") and pid " + std::to_string(m.pid) +
                                " (participant " + m.participant_guid + ") both claim it";
        if (!running) throw std::runtime_error(why);
        if (fatal.empty()) fatal = why;
        continue;
      }
      if (m.state == bus::ProcessState::done) rejected[who] = rejected_counts(m.message);
      if (m.state == bus::ProcessState::ready) ready.insert(who);
      if (m.state == bus::ProcessState::failed) {
        const std::string why = who + " (pid " + std::to_string(m.pid) + ") failed: " + m.message;
        if (!running) throw std::runtime_error(why);
        if (fatal.empty()) fatal = why;  // running: keep what was recorded
        nlohmann::json ev = parse_event(m.message);
        ev["process"] = who;
        ev["state"] = "failed";
        ev["t_wall_ns"] = m.stamp_wall_ns;
        events.push_back(ev);
        failed.insert(who);
      }
      if (!m.message.empty() && m.state == bus::ProcessState::running) {
        nlohmann::json ev = parse_event(m.message);
        ev["process"] = who;
        if (m.kind == bus::ProcessKind::plant && ev.value("event", "") == "agent_lost" && ev.contains("id") &&
            ev.contains("tick"))
          lost_from[static_cast<DroneId>(ev["id"].get<double>())] = static_cast<std::int64_t>(ev["tick"].get<double>());
        events.push_back(ev);
      }
    }
  };
  const auto discovery_deadline = Clock::now() + o.node.discovery_timeout;
  std::string why;
  for (;;) {
    check_alive();
    take_statuses();
    const bool data = lockstep ? record_r->matched() >= 1
                               : state_r->matched() >= 1 && err_r->matched() >= n && cmd_r->matched() >= n;
    const bool ours = data && ctl_w->matched() >= 1 && clock_w->matched() >= 1;
    if (ours && ready.size() == expected.size()) break;
    if (Clock::now() >= discovery_deadline) {
      std::string missing;
      for (const auto& e : expected)
        if (!ready.count(e)) missing += " " + e;
      throw std::runtime_error("discovery timed out; not ready:" + (missing.empty() ? std::string(" (our endpoints)") : missing));
    }
    status_r->wait(kPollSlice);
  }
  bus::RunControlMsg start;
  start.run_id = o.node.run_id;
  start.command = bus::RunCommand::start;
  start.time_mode = o.node.time_mode;
  // Real time: sim time 0 a little ahead, so every process starts its clock at the same instant.
  start.t0_wall_ns = bus::wall_clock_ns() + (o.node.time_mode == bus::TimeMode::realtime ? 500'000'000 : 0);
  start.duration_s = s.duration_s;
  start.n_drones = static_cast<std::int32_t>(N);
  start.seed = s.seed;
  ctl_w->write(start);
  const double discovery_s = std::chrono::duration<double>(Clock::now() - wall0).count();
  log("all " + std::to_string(expected.size()) + " processes ready after " + std::to_string(discovery_s) + " s");
  const auto run0 = Clock::now();
  running = true;
  if (o.node.time_mode == bus::TimeMode::realtime) {
    RealtimeInputs in{*state_r, *err_r, *cmd_r, *status_r, *ctl_w, start, discovery_s, events};
    return collect_realtime(s, o, in, [&] {
      check_alive();
      if (!fatal.empty()) throw std::runtime_error(fatal);
    }, stop);
  }

  // 2. Gather tick by tick.
  std::vector<sim::Inbox> inboxes;  // the agents' link models replayed: links.json
  for (std::size_t i = 0; i < N; ++i) inboxes.emplace_back(s, i);
  for (std::size_t j = 0; j < N; ++j)
    if (s.drones[j].kind == DroneKind::flying)
      for (std::size_t i = 0; i < N; ++i)
        if (i != j && s.drones[i].kind == DroneKind::flying) inboxes[i].preroll(s.drones[j].id, sim::resting_error_state(s, j));
  sim::MetricsAccumulator metrics(s);
  sim::RunOutput out;
  const std::int64_t K = sim::tick_count(s);
  if (o.record_trajectories) out.trajectories_csv = sim::trajectory_csv_header();
  std::map<std::int64_t, bus::TickRecordMsg> partial;  // records taken, not yet complete (their first copy)
  // A tick is complete with every flying drone's state, and the command (which carries the error state) of
  // every agent not lost by then (a lost agent's drone is still integrated by the plant).
  auto agent_in = [&](std::size_t i, std::int64_t k) {
    auto it = lost_from.find(s.drones[i].id);
    return it == lost_from.end() || k < it->second;
  };
  auto find = [](const auto& v, std::int32_t id) {
    auto it = std::find_if(v.begin(), v.end(), [&](const auto& m) { return m.id == id; });
    return it == v.end() ? nullptr : &*it;
  };
  // What tick k's record still lacks: "" (no allocation) if it is complete.
  auto missing_of = [&](const bus::TickRecordMsg* r, std::int64_t k) {
    std::string missing;
    for (std::size_t i = 0; i < N; ++i) {
      if (s.drones[i].kind != DroneKind::flying) continue;
      const DroneId id = s.drones[i].id;
      if (!r || !find(r->drones, id)) missing += " state " + std::to_string(id);
      if (agent_in(i, k) && (!r || !find(r->commands, id))) missing += " command " + std::to_string(id);
    }
    return missing;
  };
  std::vector<bus::TickRecordMsg> records;
  sim::TickFrame frame = sim::empty_frame(s);
  std::int64_t next = 0;
  // The results of the ticks recorded so far (all of them, or up to a fatal failure).
  auto finish = [&] {
    // The nodes' edge counts come with their last Status (bounded wait: a lost node sends none).
    const auto counts_by = Clock::now() + 2s;
    while (rejected.size() + lost_from.size() + failed.size() < expected.size() && Clock::now() < counts_by) {
      status_r->wait(std::chrono::milliseconds(20));
      take_statuses();
    }
    nlohmann::json counts = rejected_counts(edge.summary());
    counts["unknown_process_status"] = unknown_statuses;
    rejected["orchestrator"] = counts;
    const double run_s = std::chrono::duration<double>(Clock::now() - run0).count();
    out.metrics = metrics.finish(run_s);
    out.metrics["backend"] = "dds";
    out.metrics["time_mode"] = bus::to_string(o.node.time_mode);
    out.metrics["vendor"] = bus::to_string(p.vendor());
    out.metrics["discovery_s"] = discovery_s;
    out.metrics["events"] = events;
    out.metrics["ticks_recorded"] = next;
    out.metrics["rejected_at_edge"] = rejected;
    out.links = nlohmann::json::array();
    for (std::size_t i = 0; i < N; ++i)
      if (!frame.drones[i].is_virtual)
        for (auto& l : inboxes[i].stats_json()) out.links.push_back(l);
    bus::RunControlMsg done = start;
    done.command = bus::RunCommand::stop;
    ctl_w->write(done);
    return out;
  };
  auto last_progress = Clock::now();
  while (next < K) {
    check_alive();
    records.clear();
    record_r->take(records);
    constexpr std::int64_t ahead = kLockstepWindow + 2;  // the plant runs at most this far ahead of `next`
    for (auto& m : records) {
      if (!edge.pass(m, next, ahead) || m.tick >= K) continue;
      auto [it, fresh] = partial.try_emplace(m.tick, std::move(m));  // moves only if fresh
      if (fresh) continue;
      // Another record of a tick already held (a duplicate, or a stray writer's): it only fills what is missing.
      for (const auto& d : m.drones)
        if (!find(it->second.drones, d.id)) it->second.drones.push_back(d);
      for (const auto& c : m.commands)
        if (!find(it->second.commands, c.id)) it->second.commands.push_back(c);
    }
    take_statuses();
    bool progressed = false;
    for (auto it = partial.find(next); it != partial.end() && missing_of(&it->second, next).empty();
         it = partial.find(next)) {
      const bus::TickRecordMsg& r = it->second;
      const double t = sim::tick_time(s, next);
      frame.k = next;
      frame.t = t;
      for (std::size_t i = 0; i < N; ++i) {
        sim::DroneTick& d = frame.drones[i];
        if (d.is_virtual) {
          d.x = sim::virtual_drone_state(s, s.drones[i], t);
          continue;
        }
        d.x = to_state(*find(r.drones, s.drones[i].id));
        if (const bus::CommandMsg* c = find(r.commands, s.drones[i].id)) {
          d.e = to_error(*c);
          d.u = sim::limited(s, to_command(*c));
          d.status = static_cast<agent::Status>(c->status);
        } else if (t - sim::tick_time(s, lost_from.at(s.drones[i].id)) >= s.faults.command_hold_s) {
          d.u = Command{};  // the plant's policy: held command_hold_s, then motors off; its last e stays
        }
      }
      for (std::size_t j = 0; j < N; ++j)
        if (!frame.drones[j].is_virtual && find(r.commands, frame.drones[j].id))
          for (std::size_t i = 0; i < N; ++i)
            if (i != j && !frame.drones[i].is_virtual) inboxes[i].deliver(frame.drones[j].id, frame.drones[j].e, next, t);
      for (std::size_t i = 0; i < N; ++i)
        if (!frame.drones[i].is_virtual) inboxes[i].read(t);
      metrics.add(frame);
      if (o.record_trajectories) sim::append_trajectory_rows(frame, out.trajectories_csv);
      partial.erase(it);
      ++next;
      progressed = true;
    }
    if (!fatal.empty()) {  // every complete tick is in; let the agents report how they noticed (a lease)
      const auto grace_end = Clock::now() + 2 * lease_of(s) + 1s;
      auto all_failed = [&] {
        for (const DroneSpec& d : s.drones)
          if (d.kind == DroneKind::flying && !lost_from.count(d.id) && !failed.count(key(bus::ProcessKind::agent, d.id)))
            return false;
        return true;
      };
      while (!all_failed() && Clock::now() < grace_end && !stop.load()) {
        status_r->wait(kPollSlice);
        take_statuses();
      }
      throw sim::RunFailed(fatal, finish());
    }
    if (progressed) {
      last_progress = Clock::now();
      bus::ClockMsg ack;
      ack.tick = next - 1;
      ack.t = sim::tick_time(s, next - 1);
      clock_w->write(ack);
    } else {
      if (Clock::now() - last_progress > 2 * o.node.tick_timeout) {
        auto it = partial.find(next);
        const std::string missing = missing_of(it == partial.end() ? nullptr : &it->second, next);
        throw std::runtime_error("no progress at tick " + std::to_string(next) + " for " +
                                 std::to_string(std::chrono::duration<double>(2 * o.node.tick_timeout).count()) +
                                 " s; missing:" + missing);
      }
      record_r->wait(std::chrono::milliseconds(5));
    }
  }
  return finish();
}

}  // namespace swarmsim::dds
