#include "realtime.hpp"

#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <optional>
#include <stdexcept>

#include "convert.hpp"
#include "edge.hpp"
#include "swarmsim/plant/dynamics.hpp"
#include "swarmsim/sim/metrics.hpp"
#include "swarmsim/sim/setup.hpp"
#include "swarmsim/sim/trajectory_csv.hpp"

namespace swarmsim::dds {

bool sleep_until_wall(std::int64_t wall_ns, const std::atomic<bool>& stop) {
  const std::int64_t slice = 50'000'000;  // wake at least every 50 ms to see stop
  for (;;) {
    if (stop.load()) return false;
    const std::int64_t now = bus::wall_clock_ns();
    if (now >= wall_ns) return true;
    const std::int64_t target = std::min(wall_ns, now + slice);
    timespec ts{static_cast<time_t>(target / 1'000'000'000), static_cast<long>(target % 1'000'000'000)};
    ::clock_nanosleep(CLOCK_REALTIME, TIMER_ABSTIME, &ts, nullptr);
  }
}

Percentiles percentiles(std::vector<double>& v) {
  Percentiles p;
  if (v.empty()) return p;
  std::sort(v.begin(), v.end());
  p.median = v[v.size() / 2];
  p.p99 = v[std::min(v.size() - 1, static_cast<std::size_t>(std::ceil(0.99 * static_cast<double>(v.size()))) - 1)];
  p.max = v.back();
  return p;
}

int plant_realtime_loop(const Scenario& s, const bus::RunControlMsg& start,
                        bus::Writer<bus::SwarmStateMsg>& state_w, bus::Reader<bus::CommandMsg>& cmd_r,
                        StatusPublisher& status, const std::atomic<bool>& stop) {
  const std::int64_t K = sim::tick_count(s);
  const std::int64_t tick_ns = static_cast<std::int64_t>(std::llround(1e9 * sim::tick_s(s)));
  std::vector<std::size_t> flying;
  std::map<DroneId, std::size_t> index;
  std::vector<DroneState> x(s.drones.size());
  for (std::size_t i = 0; i < s.drones.size(); ++i)
    if (s.drones[i].kind == DroneKind::flying) {
      flying.push_back(i);
      index[s.drones[i].id] = i;
      x[i] = s.drones[i].initial;
    }
  std::vector<Command> applied(s.drones.size());
  std::vector<std::int64_t> newest_tick(s.drones.size(), -1);
  std::vector<Command> newest(s.drones.size());
  std::vector<double> missing_since(s.drones.size(), -1.0);
  std::vector<std::int64_t> last_heard(s.drones.size(), start.t0_wall_ns);
  std::vector<bool> lost(s.drones.size(), false);
  bool ever_lost = false;
  Edge edge(s);
  std::uint64_t command_misses = 0, late_wakeups = 0;
  std::vector<bus::CommandMsg> got;
  bus::SwarmStateMsg frame;
  for (std::int64_t k = 0; k < K; ++k) {
    if (!sleep_until_wall(start.t0_wall_ns + k * tick_ns, stop)) return kNodeStopped;
    if (bus::wall_clock_ns() - (start.t0_wall_ns + k * tick_ns) > tick_ns) ++late_wakeups;
    const double t = sim::tick_time(s, k);
    if (k > 0) {  // integrate [t_{k-1}, t_k] with the newest command received by now
      got.clear();
      cmd_r.take(got);
      const std::int64_t now = bus::wall_clock_ns();
      for (const auto& m : got) {
        if (!edge.pass(m, 0, k - 1)) continue;  // garbage, or a tick not yet integrated
        auto it = index.find(m.id);
        if (it == index.end() || m.tick <= newest_tick[it->second]) continue;
        newest_tick[it->second] = m.tick;
        newest[it->second] = to_command(m);
        last_heard[it->second] = now;
        if (lost[it->second]) {
          lost[it->second] = false;
          status.publish(bus::ProcessState::running, "agent_back id=" + std::to_string(m.id) + " tick=" + std::to_string(k));
        }
      }
      // The DDS deadline (faults.lease_s) names an agent that stopped commanding: an agent_lost event.
      for (std::int64_t key : cmd_r.take_silenced()) {
        auto it = index.find(static_cast<DroneId>(key));
        if (it == index.end() || lost[it->second]) continue;
        lost[it->second] = ever_lost = true;
        status.publish(bus::ProcessState::running,
                       agent_lost_message(s, static_cast<DroneId>(key), k, t, "deadline",
                                          1e-9 * static_cast<double>(now - last_heard[it->second]),
                                          cmd_r.writers_not_alive()));
      }
      for (std::size_t i : flying) {
        if (newest_tick[i] == k - 1) {
          applied[i] = sim::limited(s, newest[i]);
          missing_since[i] = -1.0;
        } else {
          ++command_misses;
          if (newest_tick[i] >= 0) applied[i] = sim::limited(s, newest[i]);  // the newest one held
          if (missing_since[i] < 0) missing_since[i] = t;
          if (t - missing_since[i] >= s.faults.command_hold_s) applied[i] = Command{};  // motors off
        }
        x[i] = sim::plant_tick(s, i, x[i], applied[i]);
      }
    }
    frame.tick = k;
    frame.t = t;
    frame.drones.clear();
    for (std::size_t i : flying)
      frame.drones.push_back(to_msg(s.drones[i].id, x[i], plant::resting_on_ground(x[i], applied[i], s.drones[i].body)));
    state_w.write(frame);
  }
  status.msg().tick = K;
  status.msg().deadline_misses = command_misses;
  status.publish(bus::ProcessState::done, "command_misses=" + std::to_string(command_misses) +
                                              " late_wakeups=" + std::to_string(late_wakeups) + " " + edge.summary());
  status.flush();
  state_w.wait_acknowledged(std::chrono::seconds(2));
  return ever_lost ? kNodePeerLost : kNodeOk;
}

int agent_realtime_loop(const Scenario& s, std::size_t me, const std::vector<std::size_t>& senders,
                        const bus::RunControlMsg& start, agent::Controller& ctl, sim::Inbox& inbox,
                        bus::Reader<bus::SwarmStateMsg>& state_r, bus::Reader<bus::ErrorStateMsg>& err_r,
                        bus::Writer<bus::ErrorStateMsg>& err_w, bus::Writer<bus::CommandMsg>& cmd_w,
                        bus::Reader<bus::RunControlMsg>& ctl_r, const NodeOptions& o, StatusPublisher& status,
                        const std::atomic<bool>& stop) {
  const DroneId id = s.drones[me].id;
  const std::int64_t K = sim::tick_count(s);
  const std::int64_t tick_ns = static_cast<std::int64_t>(std::llround(1e9 * sim::tick_s(s)));
  const std::int64_t end_wall = start.t0_wall_ns + K * tick_ns + 2'000'000'000;  // plant done + 2 s
  std::map<DroneId, std::int64_t> last_seq;
  for (std::size_t j : senders) last_seq[s.drones[j].id] = -1;
  std::vector<bus::SwarmStateMsg> states;
  std::vector<bus::ErrorStateMsg> errs;
  std::vector<bus::RunControlMsg> ctl_msgs;
  std::vector<double> age_us;  // age of each neighbour sample when this agent first used it
  age_us.reserve(static_cast<std::size_t>(K) * senders.size());
  std::int64_t last_k = -1, skipped = 0, late = 0, ticks = 0;
  Edge edge(s);
  double now_prev = 0.0;
  int rc = kNodeOk;
  while (last_k < K - 1) {
    if (stop.load()) {
      rc = kNodeStopped;
      break;
    }
    ctl_msgs.clear();
    ctl_r.take(ctl_msgs);
    bool stopped = false;
    for (const auto& m : ctl_msgs) stopped = stopped || (m.run_id == o.run_id && m.command == bus::RunCommand::stop);
    if (stopped || bus::wall_clock_ns() > end_wall) break;
    states.clear();
    state_r.take(states);
    const bus::SwarmStateMsg* newest = nullptr;
    for (const auto& m : states)
      if (edge.pass(m, 0, K) && m.tick > last_k && (!newest || m.tick > newest->tick)) newest = &m;
    const bus::DroneStateMsg* mine = newest ? find_drone(*newest, id) : nullptr;
    if (!mine) {
      state_r.wait(std::chrono::milliseconds(20));
      continue;
    }
    const std::int64_t k = newest->tick;
    if (last_k >= 0) skipped += k - last_k - 1;  // states this agent had no time for
    last_k = k;
    ++ticks;
    const DroneState x = to_state(*mine);
    const double t = sim::tick_time(s, k);
    const ErrorState e = ctl.error_state(x, t);
    err_w.write(error_msg(id, k, t, e));
    errs.clear();
    err_r.take(errs);
    const std::int64_t now_wall = bus::wall_clock_ns();
    for (const auto& m : errs) {
      if (m.id == id || !edge.pass(m, 0, K)) continue;
      auto it = last_seq.find(m.id);
      if (it == last_seq.end() || m.seq <= it->second) continue;  // own, unknown, or stale
      age_us.push_back(1e-3 * static_cast<double>(now_wall - m.stamp_wall_ns));
      it->second = m.seq;
      inbox.deliver(m.id, to_error(m), m.seq, m.t_send);
    }
    // The link models run in wall time since t0: a sample is readable once its modelled delay has passed.
    const double now_sim = std::max(now_prev, 1e-9 * static_cast<double>(now_wall - start.t0_wall_ns));
    now_prev = now_sim;
    const agent::ControlOutput c = ctl.update(x, inbox.read(now_sim), t);
    const bus::CommandMsg cm = command_msg(id, k, c, e);
    cmd_w.write(cm);
    if (cm.stamp_wall_ns > start.t0_wall_ns + (k + 1) * tick_ns) ++late;  // after the plant integrated
  }
  const Percentiles lat = percentiles(age_us);
  char msg[400];
  std::snprintf(msg, sizeof msg, "ticks=%lld skipped=%lld late=%lld age_us_median=%.1f age_us_p99=%.1f age_us_max=%.1f %s",
                static_cast<long long>(ticks), static_cast<long long>(skipped), static_cast<long long>(late), lat.median,
                lat.p99, lat.max, edge.summary().c_str());
  status.msg().tick = last_k;
  status.msg().deadline_misses = static_cast<std::uint64_t>(skipped + late);
  status.publish(rc == kNodeOk ? bus::ProcessState::done : bus::ProcessState::failed, msg);
  status.flush();
  cmd_w.wait_acknowledged(std::chrono::seconds(1));
  return rc;
}


sim::RunOutput collect_realtime(const Scenario& s, const CollectorOptions& o, RealtimeInputs& in,
                                const std::function<void()>& check_alive, const std::atomic<bool>& stop) {
  const std::size_t N = s.drones.size();
  const std::int64_t K = sim::tick_count(s);
  const std::int64_t tick_ns = static_cast<std::int64_t>(std::llround(1e9 * sim::tick_s(s)));
  std::map<DroneId, std::size_t> index;
  for (std::size_t i = 0; i < N; ++i) index[s.drones[i].id] = i;
  std::vector<std::vector<std::optional<bus::DroneStateMsg>>> states(static_cast<std::size_t>(K), std::vector<std::optional<bus::DroneStateMsg>>(N));
  std::vector<std::map<std::int64_t, bus::CommandMsg>> commands(N);
  std::vector<std::map<std::int64_t, bus::ErrorStateMsg>> errors(N);
  std::vector<double> err_latency_us, cmd_latency_us;
  nlohmann::json agents = nlohmann::json::array(), plant_report;
  std::size_t done = 0;
  const std::size_t expected_done = 1 + static_cast<std::size_t>(flying_count(s));
  const std::int64_t give_up = in.start.t0_wall_ns + K * tick_ns + 10'000'000'000;
  std::vector<bus::SwarmStateMsg> st;
  std::vector<bus::ErrorStateMsg> er;
  std::vector<bus::CommandMsg> cm;
  std::vector<bus::StatusMsg> ss;
  std::set<std::int32_t> silent;  // agents the plant has lost: no `done` will come from them
  while (done + silent.size() < expected_done) {
    check_alive();
    if (stop.load()) throw sim::Interrupted();
    if (bus::wall_clock_ns() > give_up) throw std::runtime_error("real-time run did not finish 10 s after its end");
    st.clear();
    er.clear();
    cm.clear();
    ss.clear();
    in.state_r.take(st);
    in.err_r.take(er);
    in.cmd_r.take(cm);
    in.status_r.take(ss);
    const std::int64_t now = bus::wall_clock_ns();
    for (const auto& m : st) {
      if (m.tick < 0 || m.tick >= K) continue;
      for (const auto& d : m.drones) {
        auto it = index.find(d.id);
        if (it != index.end()) states[static_cast<std::size_t>(m.tick)][it->second] = d;
      }
    }
    for (const auto& m : er) {
      auto it = index.find(m.id);
      if (it == index.end()) continue;
      err_latency_us.push_back(1e-3 * static_cast<double>(now - m.stamp_wall_ns));
      errors[it->second][m.seq] = m;
    }
    for (const auto& m : cm) {
      auto it = index.find(m.id);
      if (it == index.end()) continue;
      cmd_latency_us.push_back(1e-3 * static_cast<double>(now - m.stamp_wall_ns));
      commands[it->second][m.tick] = m;
    }
    for (const auto& m : ss) {
      if (m.run_id != o.node.run_id) continue;
      if (m.state == bus::ProcessState::running && m.kind == bus::ProcessKind::plant && !m.message.empty()) {
        nlohmann::json ev = parse_event(m.message);
        ev["process"] = "plant 0";
        in.events.push_back(ev);
        const std::string what = ev.value("event", "");
        if (what == "agent_lost" && ev.contains("id")) silent.insert(static_cast<std::int32_t>(ev["id"].get<double>()));
        if (what == "agent_back" && ev.contains("id")) silent.erase(static_cast<std::int32_t>(ev["id"].get<double>()));
        continue;
      }
      if (m.state == bus::ProcessState::failed)
        throw std::runtime_error(std::string(bus::to_string(m.kind)) + " " + std::to_string(m.id) + " failed: " + m.message);
      if (m.state != bus::ProcessState::done) continue;
      ++done;
      nlohmann::json r = parse_event(m.message);
      r["deadline_misses"] = m.deadline_misses;
      if (m.kind == bus::ProcessKind::plant) {
        plant_report = r;
      } else {
        r["id"] = m.id;
        agents.push_back(r);
      }
    }
    in.err_r.wait(std::chrono::milliseconds(20));  // wakes as error states arrive: their latency is one hop
  }
  const double run_s = 1e-9 * static_cast<double>(bus::wall_clock_ns() - in.start.t0_wall_ns);
  bus::RunControlMsg stop_msg = in.start;
  stop_msg.command = bus::RunCommand::stop;
  in.ctl_w.write(stop_msg);

  // Frames: the plant's states; each agent's command and error state of that tick, or its newest earlier one.
  sim::MetricsAccumulator metrics(s);
  sim::RunOutput out;
  if (o.record_trajectories) out.trajectories_csv = sim::trajectory_csv_header();
  sim::TickFrame frame = sim::empty_frame(s);
  std::int64_t frames_missing = 0;
  for (std::int64_t k = 0; k < K; ++k) {
    const double t = sim::tick_time(s, k);
    bool complete = true;
    for (std::size_t i = 0; i < N; ++i) {
      sim::DroneTick& d = frame.drones[i];
      if (d.is_virtual) {
        d.x = sim::virtual_drone_state(s, s.drones[i], t);
        continue;
      }
      const auto& sk = states[static_cast<std::size_t>(k)][i];
      if (!sk) {
        complete = false;
        break;
      }
      d.x = to_state(*sk);
      auto c = commands[i].upper_bound(k);
      if (c != commands[i].begin()) {
        --c;
        d.u = sim::limited(s, to_command(c->second));
        d.status = static_cast<agent::Status>(c->second.status);
      }
      auto e = errors[i].upper_bound(k);
      if (e != errors[i].begin()) d.e = to_error(std::prev(e)->second);
    }
    if (!complete) {
      ++frames_missing;
      continue;
    }
    frame.k = k;
    frame.t = t;
    metrics.add(frame);
    if (o.record_trajectories) sim::append_trajectory_rows(frame, out.trajectories_csv);
  }
  out.metrics = metrics.finish(run_s);
  out.metrics["backend"] = "dds";
  out.metrics["time_mode"] = "realtime";
  out.metrics["discovery_s"] = in.discovery_s;
  out.metrics["events"] = in.events;
  const Percentiles le = percentiles(err_latency_us), lc = percentiles(cmd_latency_us);
  double misses = plant_report.value("command_misses", 0.0);
  const double slots = static_cast<double>(K) * static_cast<double>(flying_count(s));
  out.metrics["realtime"] = {
      {"plant", plant_report},
      {"agents", agents},
      {"frames_missing", frames_missing},
      {"command_deadline_miss_fraction", slots > 0 ? misses / slots : 0.0},
      {"holds_rate", slots > 0 && misses / slots < 0.01},
      {"one_hop_latency_us",
       {{"error_state", {{"median", le.median}, {"p99", le.p99}, {"max", le.max}}},
        {"command", {{"median", lc.median}, {"p99", lc.p99}, {"max", lc.max}}}}}};
  out.links = nlohmann::json::array();  // the agents' link statistics stay with the agents in real time
  return out;
}

}  // namespace swarmsim::dds
