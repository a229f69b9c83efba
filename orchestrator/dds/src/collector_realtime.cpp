// The collector in real time. Frames: the plant's states; each agent's command and error state of that
// tick, or its newest earlier one.
#include "collector_realtime.hpp"

#include <map>
#include <optional>
#include <set>
#include <stdexcept>

#include "status_json.hpp"
#include "swarmsim/bus/wall_clock.hpp"
#include "swarmsim/node/convert.hpp"
#include "swarmsim/plant/plant_step.hpp"
#include "swarmsim/scenario/setup.hpp"
#include "swarmsim/sim/frame.hpp"
#include "swarmsim/sim/metrics.hpp"
#include "swarmsim/sim/trajectory_csv.hpp"

namespace swarmsim::dds {

sim::RunOutput collect_realtime(const Scenario& s, const CollectorOptions& o, RealtimeInputs& in,
                                const std::function<void()>& check_alive, const std::atomic<bool>& stop) {
  const std::size_t N = s.drones.size();
  const std::int64_t K = tick_count(s);
  const std::int64_t tick_ns = node::tick_ns(s);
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
  std::set<std::int32_t> agents_done;
  std::string failure;  // why the run cannot end whole: what was recorded is still written (RunFailed)
  nlohmann::json reports_missing = nlohmann::json::array();  // processes that sent no end-of-run report
  while (done + silent.size() < expected_done && failure.empty()) {
    check_alive();
    if (stop.load()) throw sim::Interrupted();
    if (bus::wall_clock_ns() > give_up) {
      failure = "real-time run did not finish 10 s after its end: no end-of-run report from";
      if (plant_report.is_null()) {
        failure += " the plant";
        reports_missing.push_back("plant");
      }
      for (const DroneSpec& d : s.drones)
        if (d.kind == DroneKind::flying && !agents_done.count(d.id) && !silent.count(d.id)) {
          failure += " agent " + std::to_string(d.id);
          reports_missing.push_back("agent " + std::to_string(d.id));
        }
      break;
    }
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
      if (m.state == bus::ProcessState::running && m.kind == bus::ProcessKind::plant && m.event.kind != bus::EventKind::none) {
        in.events.push_back(event_json(s, m));
        if (m.event.kind == bus::EventKind::agent_lost) silent.insert(m.event.drone);
        if (m.event.kind == bus::EventKind::agent_back) silent.erase(m.event.drone);
        continue;
      }
      if (m.state == bus::ProcessState::failed) {
        failure = std::string(bus::to_string(m.kind)) + " " + std::to_string(m.id) + " failed: " + m.message;
        break;
      }
      if (m.state != bus::ProcessState::done) continue;
      ++done;
      if (m.kind == bus::ProcessKind::plant) {
        plant_report = realtime_report_json(m);
      } else {
        agents.push_back(realtime_report_json(m));
        agents_done.insert(m.id);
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
  sim::TickFrame frame = sim::empty_frame(s);
  std::int64_t frames_missing = 0;
  for (std::int64_t k = 0; k < K; ++k) {
    const double t = tick_time(s, k);
    bool complete = true;
    for (std::size_t i = 0; i < N; ++i) {
      sim::DroneTick& d = frame.drones[i];
      if (d.is_virtual) {
        d.x = virtual_drone_state(s, s.drones[i], t);
        continue;
      }
      const auto& sk = states[static_cast<std::size_t>(k)][i];
      if (!sk) {
        complete = false;
        break;
      }
      d.x = node::to_state(*sk);
      auto c = commands[i].upper_bound(k);
      if (c != commands[i].begin()) {
        --c;
        d.u = plant::limited(s, node::to_command(c->second));
        d.status = static_cast<agent::Status>(c->second.status);
      }
      auto e = errors[i].upper_bound(k);
      if (e != errors[i].begin()) d.e = node::to_error(std::prev(e)->second);
    }
    if (!complete) {
      ++frames_missing;
      continue;
    }
    frame.k = k;
    frame.t = t;
    metrics.add(frame);
    if (o.trajectories) o.trajectories->add(frame);
  }
  out.metrics = metrics.finish(run_s);
  out.metrics["backend"] = "dds";
  out.metrics["time_mode"] = "realtime";
  out.metrics["discovery_s"] = in.discovery_s;
  out.metrics["events"] = in.events;
  const node::Percentiles le = node::percentiles(err_latency_us), lc = node::percentiles(cmd_latency_us);
  // The plant counts the command deadline misses: without its report they are unknown (null), not 0.
  const double slots = static_cast<double>(K) * static_cast<double>(flying_count(s));
  nlohmann::json miss_fraction = nullptr, holds_rate = nullptr;
  if (plant_report.is_object() && slots > 0) {
    miss_fraction = plant_report.value("command_misses", 0.0) / slots;
    holds_rate = miss_fraction.get<double>() < 0.01;
  }
  out.metrics["realtime"] = {
      {"plant", plant_report},
      {"agents", agents},
      {"frames_missing", frames_missing},
      {"reports_missing", reports_missing},
      {"command_deadline_miss_fraction", miss_fraction},
      {"holds_rate", holds_rate},
      {"one_hop_latency_us",
       {{"error_state", {{"median", le.median}, {"p99", le.p99}, {"max", le.max}}},
        {"command", {{"median", lc.median}, {"p99", lc.p99}, {"max", lc.max}}}}}};
  out.links = sim::LinksJson();  // the agents' link statistics stay with the agents in real time
  if (!failure.empty()) {
    out.metrics["ticks_recorded"] = K - frames_missing;
    throw sim::RunFailed(failure, std::move(out));
  }
  return out;
}

}  // namespace swarmsim::dds
