#include "swarmsim/sweep/run_result.hpp"

#include <cmath>
#include <map>
#include <mutex>
#include <stdexcept>

#include "swarmsim/sim/inproc.hpp"

namespace swarmsim::sweep {

namespace {
using nlohmann::json;

json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
double number_of(const json& j) { return j.is_number() ? j.get<double>() : std::numeric_limits<double>::quiet_NaN(); }

std::map<std::string, RunOne, std::less<>>& registry() {
  static std::map<std::string, RunOne, std::less<>> r{{"inproc", run_inproc_one}};
  return r;
}
std::mutex& registry_mutex() {
  static std::mutex m;
  return m;
}
}  // namespace

RunResult result_from_metrics(const json& m) {
  RunResult r;
  if (m.contains("min_distance") && m["min_distance"].is_object()) {
    r.min_distance = m["min_distance"]["value"].get<double>();
    r.min_distance_t = m["min_distance"]["t"].get<double>();
  }
  r.verdict = sim::verdict_from_json(m);
  for (const json& d : m.at("drones")) {
    const json& q = d.at("rms_modified");
    r.rms_modified.push_back({d.at("id").get<DroneId>(), q.at("x").get<double>(), q.at("y").get<double>(),
                              q.at("z").get<double>()});
    r.max_tilt_deg = std::max(r.max_tilt_deg, d.at("max_tilt_deg").get<double>());
  }
  return r;
}

RunResult run_inproc_one(const Scenario& s) {
  sim::InprocOptions opt;
  RunResult r = result_from_metrics(sim::run_inproc(s, opt).metrics);
  r.ok = true;
  return r;
}

RunOne find_backend(std::string_view name) {
  std::lock_guard<std::mutex> lock(registry_mutex());
  auto it = registry().find(name);
  return it == registry().end() ? RunOne{} : it->second;
}

void register_backend(std::string name, RunOne run) {
  std::lock_guard<std::mutex> lock(registry_mutex());
  registry()[std::move(name)] = std::move(run);
}

std::string encode(const RunResult& r) {
  json j;
  j["ok"] = r.ok;
  j["error"] = r.error;
  j["min_distance"] = number_or_null(r.min_distance);
  j["min_distance_t"] = number_or_null(r.min_distance_t);
  j["verdict"] = sim::to_json(r.verdict);
  json rms = json::array();
  for (const DroneRms& d : r.rms_modified)
    rms.push_back({d.id, number_or_null(d.x), number_or_null(d.y), number_or_null(d.z)});
  j["rms_modified"] = rms;
  j["max_tilt_deg"] = number_or_null(r.max_tilt_deg);
  j["wall_time_s"] = r.wall_time_s;
  if (!r.kept_dir.empty()) j["kept_dir"] = r.kept_dir;
  return j.dump();  // doubles as 17 significant digits: they read back to the same bits
}

RunResult decode(std::string_view line) {
  try {
    const json j = json::parse(line);
    RunResult r;
    r.ok = j.at("ok").get<bool>();
    r.error = j.at("error").get<std::string>();
    r.min_distance = number_of(j.at("min_distance"));
    r.min_distance_t = number_of(j.at("min_distance_t"));
    r.verdict = sim::verdict_from_json(j);
    for (const json& d : j.at("rms_modified"))
      r.rms_modified.push_back({d.at(0).get<DroneId>(), number_of(d.at(1)), number_of(d.at(2)), number_of(d.at(3))});
    r.max_tilt_deg = number_of(j.at("max_tilt_deg"));
    r.wall_time_s = j.at("wall_time_s").get<double>();
    r.kept_dir = j.value("kept_dir", "");
    return r;
  } catch (const json::exception& e) {
    throw std::runtime_error(std::string("malformed run result: ") + e.what());
  }
}

}  // namespace swarmsim::sweep
