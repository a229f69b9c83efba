#include "swarmsim/sim/results.hpp"

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>

#include "swarmsim/scenario/load.hpp"

namespace swarmsim::sim {

void write_results(ResultsDir& rd, const Scenario& s, const RunOutput& out, TrajectorySink* trajectories) {
  if (trajectories) trajectories->finish();
  rd.write("scenario.yaml", scenario_to_yaml(s));
  rd.write("metrics.json", out.metrics.dump(2) + "\n");
  rd.write("links.json", [&](const std::function<void(std::string_view)>& piece) {
    out.links.write(piece);
    piece("\n");
  });
  if (!out.link_record.empty()) rd.write("link_record.csv", out.link_record);
  rd.commit();
}

namespace {
std::string num(const nlohmann::json& v, const char* fmt = "%.4f") {
  if (v.is_null()) return "never";
  char b[64];
  std::snprintf(b, sizeof b, fmt, v.get<double>());
  return b;
}
}  // namespace

std::string links_summary(const Scenario& s) {
  auto one = [](const netem::LinkConfig& c) {
    char b[200];
    std::snprintf(b, sizeof b, "%s (%s, delay %g s, loss %g, stale: %s)", c.preset.c_str(),
                  std::string(netem::to_string(c.mode)).c_str(), c.delay_s, c.loss,
                  std::string(netem::to_string(c.stale)).c_str());
    return std::string(b);
  };
  std::string out = "links: default " + one(s.links.default_link);
  if (!s.links.overrides.empty()) out += "; " + std::to_string(s.links.overrides.size()) + " overrides (links.json)";
  return out + "\n";
}

std::string sanity_summary(const nlohmann::json& m) {
  if (!m.contains("sanity")) return "";
  const auto& events = m["sanity"]["events"];
  if (events.empty()) return "physics: sane (no flip, thrust beyond the body, ground strike or contact, arena exit, "
                             "non-finite state, degraded controller)\n";
  std::string s = "physics: NOT SANE, " + std::to_string(events.size()) + " episode(s):";
  for (const auto& [kind, n] : m["sanity"]["counts"].items())
    if (n.get<long long>() > 0) s += " " + kind + " " + std::to_string(n.get<long long>());
  s += "\n";
  std::size_t shown = 0;
  for (const auto& e : events) {
    if (++shown > 8) {
      s += "  ... (every episode in metrics.json, sanity.events)\n";
      break;
    }
    char b[200];
    std::string what;
    if (e.contains("max_tilt_deg")) what = "tilt up to " + num(e["max_tilt_deg"], "%.1f") + " deg";
    else if (e.contains("max_thrust_N"))
      what = "thrust up to " + num(e["max_thrust_N"], "%.3f") + " N, above " + num(e["limit_N"], "%.3f") +
             " N (body.max_thrust_to_weight x m g; the default 2 is assumed)";
    else if (e.contains("speed_mps")) what = "at " + num(e["speed_mps"], "%.2f") + " m/s";
    else if (e.contains("max_distance_m")) what = "up to " + num(e["max_distance_m"], "%.2f") + " m outside";
    else if (e.contains("status")) what = e["status"].get<std::string>();
    std::snprintf(b, sizeof b, "  %s: drone %d from t = %.3f s for %lld ticks %s\n", e["event"].get<std::string>().c_str(),
                  e["id"].get<int>(), e["t"].get<double>(), e["ticks"].get<long long>(), what.c_str());
    s += b;
  }
  return s;
}

std::string format_summary(const nlohmann::json& m) {
  std::string s;
  char b[256];
  std::snprintf(b, sizeof b, "scenario %s  backend %s  seed %llu  %.3f s sim in %.3f s wall (%.3gx real time)\n",
                m.value("scenario", "?").c_str(), m.value("backend", "?").c_str(),
                static_cast<unsigned long long>(m.value("seed", 0ULL)), m.value("duration_s", 0.0),
                m.value("wall_time_s", 0.0), m["realtime_factor"].is_null() ? 0.0 : m["realtime_factor"].get<double>());
  s += b;
  const double Dt = m.value("duration_s", 0.0), ran = m.value("simulated_s", Dt);
  if (std::abs(ran - Dt) > 1e-9 * Dt) {
    std::snprintf(b, sizeof b, "duration %.9g s is not a whole number of control ticks: %.9g s simulated\n", Dt, ran);
    s += b;
  }
  if (m.contains("vendor")) {
    const std::string transport = m.value("vendor", "?") == "cyclone" ? "" : " over " + m.value("fast_transport", "udp");
    std::snprintf(b, sizeof b, "dds: vendor %s%s, %s, discovery %.3f s\n", m.value("vendor", "?").c_str(),
                  transport.c_str(), m.value("time_mode", "lockstep").c_str(), m.value("discovery_s", 0.0));
    s += b;
  }
  if (m.contains("realtime")) {
    const auto& rt = m["realtime"];
    const nlohmann::json& miss = rt.value("command_deadline_miss_fraction", nlohmann::json());  // null: no plant report
    std::ostringstream misses;
    if (miss.is_number())
      misses << std::fixed << std::setprecision(2) << 100.0 * miss.get<double>() << " % command deadline misses";
    else
      misses << "command deadline misses unknown (no report from the plant)";
    std::snprintf(b, sizeof b, "real time: %s%s; one-hop latency median %.0f us, p99 %.0f us\n", misses.str().c_str(),
                  rt.value("holds_rate", nlohmann::json()) == false ? " -- the rate was NOT held (>= 1 %)" : "",
                  rt["one_hop_latency_us"]["error_state"].value("median", 0.0),
                  rt["one_hop_latency_us"]["error_state"].value("p99", 0.0));
    s += b;
  }
  if (m.contains("processes") && m.value("duration_s", 0.0) > 0) {
    double agents = 0, plant = 0;
    int n = 0;
    for (const auto& p : m["processes"]) {
      const std::string name = p.value("process", "");
      if (name.rfind("swarm-agent", 0) == 0) {
        agents += p.value("cpu_s", 0.0);
        ++n;
      } else if (name == "swarm-plant") {
        plant = p.value("cpu_s", 0.0);
      }
    }
    if (n > 0) {
      std::snprintf(b, sizeof b, "CPU per sim s: plant %.3f, each agent %.3f (mean of %d)\n", plant / m.value("duration_s", 1.0),
                    agents / n / m.value("duration_s", 1.0), n);
      s += b;
    }
  }
  if (m["min_distance"].is_null()) {
    s += "min distance: (single drone)\n";
  } else {
    const auto& md = m["min_distance"];
    std::snprintf(b, sizeof b, "min distance: %.4f m between %d and %d at t = %.3f s (collision below %.3f m)\n",
                  md["value"].get<double>(), md["pair"][0].get<int>(), md["pair"][1].get<int>(),
                  md["t"].get<double>(), m["collision_distance_m"].get<double>());
    s += b;
  }
  const auto& cols = m["collisions"];
  if (cols.empty()) {
    s += "collisions: none\n";
  } else {
    std::snprintf(b, sizeof b, "collisions: %zu\n", cols.size());
    s += b;
    for (const auto& c : cols) {
      std::snprintf(b, sizeof b, "  %d-%d from t = %.3f s, closest %.4f m at t = %.3f s\n", c["pair"][0].get<int>(),
                    c["pair"][1].get<int>(), c["t"].get<double>(), c["distance"].get<double>(),
                    c["t_min"].get<double>());
      s += b;
    }
  }
  s += sanity_summary(m);
  s += "drone  rms(4.15) x      y      z    | first reach x     y      z   | final |p_e|  max tilt  thrust [N]\n";
  for (const auto& d : m["drones"]) {
    const auto& r = d["rms_modified"];
    const auto& fr = d["first_reach_time"];
    std::snprintf(b, sizeof b, "%5d  %8s %6s %6s | %11s %6s %6s | %9s m  %6.1f deg  %.3f..%.3f\n", d["id"].get<int>(),
                  num(r["x"]).c_str(), num(r["y"]).c_str(), num(r["z"]).c_str(), num(fr["x"], "%.3f").c_str(),
                  num(fr["y"], "%.3f").c_str(), num(fr["z"], "%.3f").c_str(), num(d["final_position_error"]).c_str(),
                  d["max_tilt_deg"].get<double>(), d["thrust_range_N"][0].get<double>(),
                  d["thrust_range_N"][1].get<double>());
    s += b;
    if (!d["controller_status_ticks"].empty()) {
      std::string st;
      for (auto it = d["controller_status_ticks"].begin(); it != d["controller_status_ticks"].end(); ++it)
        if (it.key() != "ok") st += " " + it.key() + "=" + std::to_string(it.value().get<long long>());
      if (!st.empty()) s += "       controller status ticks:" + st + "\n";
    }
  }
  return s;
}

}  // namespace swarmsim::sim
