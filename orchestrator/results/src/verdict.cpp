#include "swarmsim/sim/verdict.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

#include "swarmsim/scenario/setup.hpp"

namespace swarmsim::sim {

namespace {
using nlohmann::json;

std::int64_t count_of(const json& counts, const std::string& kind) {
  return counts.is_object() && counts.contains(kind) && counts[kind].is_number_integer() ? counts[kind].get<std::int64_t>() : 0;
}

// "agent 3", "plant 0" (a node's Status) or "swarm-agent 3", "swarm-plant" (the launcher's child): who and which.
std::optional<LostProcess> process_of(const std::string& name) {
  std::string n = name.rfind("swarm-", 0) == 0 ? name.substr(6) : name;
  if (n.rfind("plant", 0) == 0) return LostProcess{"plant", std::nullopt, std::nullopt, std::nullopt, ""};
  if (n.rfind("agent ", 0) == 0) {
    try {
      return LostProcess{"agent", std::stoi(n.substr(6)), std::nullopt, std::nullopt, ""};
    } catch (const std::exception&) {
      return std::nullopt;
    }
  }
  return std::nullopt;
}

std::optional<double> number_at(const json& j, const char* key) {
  if (j.contains(key) && j[key].is_number()) return j[key].get<double>();
  return std::nullopt;
}

// The processes lost, from the run's events: each once, with the earliest detection that says when
// (at the same time, the plant's own rather than a neighbour's).
std::vector<LostProcess> lost_from_events(const json& events) {
  std::vector<LostProcess> lost;
  auto note = [&](LostProcess p) {
    auto same = std::find_if(lost.begin(), lost.end(), [&](const LostProcess& q) { return q.who == p.who && q.id == p.id; });
    if (same == lost.end()) {
      lost.push_back(std::move(p));
    } else if (p.t && (!same->t || *p.t < *same->t ||
                       (*p.t == *same->t && same->detected_by == "neighbour_lost" && p.detected_by != "neighbour_lost"))) {
      *same = std::move(p);
    }
  };
  if (!events.is_array()) return lost;
  for (const json& ev : events) {
    if (!ev.is_object()) continue;
    const std::string kind = ev.value("event", "");
    const std::string by = ev.contains("detected_by") && ev["detected_by"].is_string() ? ev["detected_by"].get<std::string>() : "";
    std::optional<LostProcess> p;
    if (kind == "agent_lost" || kind == "neighbour_lost") {  // the plant's, or another agent's, detection
      if (!ev.contains("id") || !ev["id"].is_number_integer()) continue;
      p = LostProcess{"agent", ev["id"].get<DroneId>(), std::nullopt, std::nullopt, kind == "agent_lost" ? by : "neighbour_lost"};
    } else if (kind == "plant_lost") {  // an agent stopped hearing the plant
      p = LostProcess{"plant", std::nullopt, std::nullopt, std::nullopt, by};
    } else if (kind == "process_died" || kind == "process_failed") {  // the launcher reaped it, or it said it failed
      // A node ending with kExitPeerLost (5) lost a peer, not itself (the launcher says so: "lost").
      if (kind == "process_died" && !ev.value("lost", true)) continue;
      p = process_of(ev.value("process", ""));
      if (!p) continue;
      p->detected_by = kind == "process_died" ? "exit" : "failed";
    } else {
      continue;
    }
    p->t = number_at(ev, "t");
    if (ev.contains("tick") && ev["tick"].is_number_integer()) p->tick = ev["tick"].get<std::int64_t>();
    if (p->detected_by.empty()) p->detected_by = "unknown";
    note(std::move(*p));
  }
  return lost;
}

std::string lost_line(const LostProcess& p) {
  std::string s = p.who + (p.id ? fmt::format(" {}", *p.id) : "") + " lost";
  if (p.t) s += fmt::format(" at t = {:.3f} s", *p.t);
  if (p.tick) s += fmt::format(" (tick {})", *p.tick);
  return s + " (" + p.detected_by + ")";
}
}  // namespace

RunVerdict judge_run(const json& m, std::int64_t ticks_planned, double tick_s) {
  RunVerdict v;
  v.ticks_planned = ticks_planned;
  v.ticks_recorded = m.value("ticks", std::int64_t{0});
  v.recorded_s = static_cast<double>(v.ticks_recorded) * tick_s;
  v.lost = lost_from_events(m.value("events", json::array()));
  if (m.contains("realtime") && m["realtime"].is_object())
    for (const json& who : m["realtime"].value("reports_missing", json::array()))
      if (who.is_string())
        if (auto p = process_of(who.get<std::string>()); p &&
            std::none_of(v.lost.begin(), v.lost.end(), [&](const LostProcess& q) { return q.who == p->who && q.id == p->id; })) {
          p->detected_by = "report_missing";
          v.lost.push_back(*p);
        }
  v.collisions = m.contains("collisions") && m["collisions"].is_array() ? static_cast<std::int64_t>(m["collisions"].size()) : 0;
  const json counts = m.contains("sanity") && m["sanity"].is_object() ? m["sanity"].value("counts", json::object()) : json::object();
  json left = json::object();
  for (const std::string& k : left_physics_kinds())
    if (const std::int64_t n = count_of(counts, k); n > 0) {
      v.left_physics += n;
      left[k] = n;
    }
  v.beyond_actuator_limits = count_of(counts, "beyond_actuator_limits");
  v.controller_degraded = count_of(counts, "controller_degraded");
  v.under_resolved = m.value("under_resolved", false);
  const bool realtime = m.value("time_mode", "") == "realtime";
  double miss = 0.0;
  if (realtime) {
    const json rt = m.value("realtime", json::object());
    const json f = rt.is_object() ? rt.value("command_deadline_miss_fraction", json()) : json();
    if (!f.is_number()) {
      v.realtime = "unknown";
    } else {
      miss = f.get<double>();
      v.realtime = miss < 0.01 ? "held" : "not_held";
    }
  }
  const bool plant_lost = std::any_of(v.lost.begin(), v.lost.end(), [](const LostProcess& p) { return p.who == "plant"; });
  const bool aborted = m.contains("failure") && m["failure"].is_string();
  v.whole = v.ticks_recorded == v.ticks_planned && v.lost.empty();
  v.status = plant_lost || aborted ? "failed"
             : !v.whole           ? "incomplete"
             : v.left_physics > 0 ? "unphysical"
             : v.collisions > 0   ? "collided"
                                  : "ok";
  if (aborted) v.reasons.push_back("failed: " + m["failure"].get<std::string>());
  if (v.ticks_recorded != v.ticks_planned)
    v.reasons.push_back(fmt::format("recorded {} of {} ticks ({:.3f} s of {:.3f} s)", v.ticks_recorded, v.ticks_planned,
                                    v.recorded_s, static_cast<double>(v.ticks_planned) * tick_s));
  for (const LostProcess& p : v.lost) v.reasons.push_back(lost_line(p));
  if (v.left_physics > 0) {
    std::string kinds;
    for (const auto& [k, n] : left.items()) kinds += fmt::format("{}{} {}", kinds.empty() ? "" : ", ", k, n.get<std::int64_t>());
    v.reasons.push_back(fmt::format("{} episode(s) of states that left physics: {}", v.left_physics, kinds));
  }
  if (v.collisions > 0) v.reasons.push_back(fmt::format("{} collision episode(s)", v.collisions));
  if (v.beyond_actuator_limits > 0)
    v.reasons.push_back(fmt::format("{} episode(s) of thrust demand beyond actuator limits", v.beyond_actuator_limits));
  if (v.controller_degraded > 0)
    v.reasons.push_back(fmt::format("{} episode(s) of a degraded controller", v.controller_degraded));
  if (v.under_resolved)
    v.reasons.push_back("under-resolved: some pair's relative motion in one tick exceeded the collision distance");
  if (v.realtime == "unknown") v.reasons.push_back("real time: unknown (no end-of-run report from the plant)");
  if (v.realtime == "not_held")
    v.reasons.push_back(fmt::format("real time: not held ({:.2f} % command deadline misses, >= 1 %)", 100.0 * miss));
  return v;
}

void add_verdict(json& metrics, const Scenario& s) { metrics["verdict"] = to_json(judge_run(metrics, tick_count(s), tick_s(s))); }

json to_json(const RunVerdict& v) {
  json lost = json::array();
  for (const LostProcess& p : v.lost)
    lost.push_back({{"who", p.who},
                    {"id", p.id ? json(*p.id) : json(nullptr)},
                    {"t", p.t ? json(*p.t) : json(nullptr)},
                    {"tick", p.tick ? json(*p.tick) : json(nullptr)},
                    {"detected_by", p.detected_by}});
  return {{"status", v.status},
          {"whole", v.whole},
          {"ticks_planned", v.ticks_planned},
          {"ticks_recorded", v.ticks_recorded},
          {"recorded_s", v.recorded_s},
          {"lost", lost},
          {"collisions", v.collisions},
          {"left_physics", v.left_physics},
          {"beyond_actuator_limits", v.beyond_actuator_limits},
          {"controller_degraded", v.controller_degraded},
          {"under_resolved", v.under_resolved},
          {"realtime", v.realtime ? json(*v.realtime) : json(nullptr)},
          {"reasons", v.reasons}};
}

namespace {
const json& field(const json& v, const char* key, bool (json::*is)() const noexcept, const char* type) {
  if (!v.contains(key)) throw std::runtime_error(fmt::format("metrics.json: verdict.{} is missing", key));
  const json& f = v[key];
  if (!(f.*is)()) throw std::runtime_error(fmt::format("metrics.json: verdict.{} must be {}, got {}", key, type, f.dump()));
  return f;
}
}  // namespace

RunVerdict verdict_from_json(const json& metrics) {
  if (!metrics.is_object() || !metrics.contains("verdict"))
    throw std::runtime_error("metrics.json: no \"verdict\" (results of an older swarm, or not a metrics.json)");
  const json& j = metrics["verdict"];
  if (!j.is_object()) throw std::runtime_error("metrics.json: verdict must be an object");
  RunVerdict v;
  v.status = field(j, "status", &json::is_string, "a string").get<std::string>();
  const auto& st = run_status_values();
  if (std::find(st.begin(), st.end(), v.status) == st.end())
    throw std::runtime_error("metrics.json: verdict.status '" + v.status + "' is not one of ok, collided, unphysical, incomplete, failed");
  v.whole = field(j, "whole", &json::is_boolean, "a bool").get<bool>();
  v.ticks_planned = field(j, "ticks_planned", &json::is_number_integer, "an integer").get<std::int64_t>();
  v.ticks_recorded = field(j, "ticks_recorded", &json::is_number_integer, "an integer").get<std::int64_t>();
  v.recorded_s = field(j, "recorded_s", &json::is_number, "a number").get<double>();
  for (const json& p : field(j, "lost", &json::is_array, "an array")) {
    if (!p.is_object() || !p.contains("who") || !p["who"].is_string())
      throw std::runtime_error("metrics.json: verdict.lost: an entry without \"who\": " + p.dump());
    LostProcess l{p["who"].get<std::string>(), std::nullopt, std::nullopt, std::nullopt, p.value("detected_by", "")};
    if (p.contains("id") && p["id"].is_number_integer()) l.id = p["id"].get<DroneId>();
    if (p.contains("t") && p["t"].is_number()) l.t = p["t"].get<double>();
    if (p.contains("tick") && p["tick"].is_number_integer()) l.tick = p["tick"].get<std::int64_t>();
    v.lost.push_back(std::move(l));
  }
  v.collisions = field(j, "collisions", &json::is_number_integer, "an integer").get<std::int64_t>();
  v.left_physics = field(j, "left_physics", &json::is_number_integer, "an integer").get<std::int64_t>();
  v.beyond_actuator_limits = field(j, "beyond_actuator_limits", &json::is_number_integer, "an integer").get<std::int64_t>();
  v.controller_degraded = field(j, "controller_degraded", &json::is_number_integer, "an integer").get<std::int64_t>();
  v.under_resolved = field(j, "under_resolved", &json::is_boolean, "a bool").get<bool>();
  if (!j.contains("realtime")) throw std::runtime_error("metrics.json: verdict.realtime is missing");
  if (j["realtime"].is_string()) v.realtime = j["realtime"].get<std::string>();
  else if (!j["realtime"].is_null()) throw std::runtime_error("metrics.json: verdict.realtime must be a string or null");
  for (const json& r : field(j, "reasons", &json::is_array, "an array"))
    if (r.is_string()) v.reasons.push_back(r.get<std::string>());
  return v;
}

bool safe(const RunVerdict& v) { return v.whole && v.collisions == 0 && v.left_physics == 0; }

}  // namespace swarmsim::sim
