#include "swarmsim/sweep/keys.hpp"

#include <charconv>

#include "swarmsim/netem/link_config.hpp"
#include "swarmsim/sweep/grid.hpp"

namespace swarmsim::sweep {

namespace {

// The gain `name` of g, or nullptr if `name` is not a position gain.
double* gain(PositionGains& g, std::string_view name) {
  if (name == "kp") return &g.kp;
  if (name == "kv") return &g.kv;
  if (name == "k_avoid") return &g.k_avoid;
  return nullptr;
}

// "drones[ID].GAIN" -> the drone with that id, its gain set.
void apply_drone_key(Scenario& s, std::string_view key, double value) {
  const std::string k(key);
  const auto close = key.find(']');
  if (close == std::string_view::npos || close + 1 >= key.size() || key[close + 1] != '.')
    throw SweepError(k, "expected drones[ID].kp, drones[ID].kv or drones[ID].k_avoid");
  const std::string_view id_text = key.substr(7, close - 7);
  DroneId id = 0;
  const auto r = std::from_chars(id_text.data(), id_text.data() + id_text.size(), id);
  if (id_text.empty() || r.ec != std::errc() || r.ptr != id_text.data() + id_text.size())
    throw SweepError(k, "'" + std::string(id_text) + "' is not a drone id");
  for (DroneSpec& d : s.drones) {
    if (d.id != id) continue;
    if (d.kind != DroneKind::flying) throw SweepError(k, "drone " + std::to_string(id) + " is virtual: it has no controller");
    double* g = gain(d.gains, key.substr(close + 2));
    if (!g) throw SweepError(k, "unknown gain '" + std::string(key.substr(close + 2)) + "' (kp, kv, k_avoid)");
    *g = value;
    return;
  }
  throw SweepError(k, "no drone with id " + std::to_string(id) + " in scenario '" + s.name + "'");
}

}  // namespace

void apply_key(Scenario& s, std::string_view key, double value) {
  if (key.substr(0, 7) == "drones[") return apply_drone_key(s, key, value);
  if (key == "kp" || key == "kv" || key == "k_avoid") {
    for (DroneSpec& d : s.drones)
      if (d.kind == DroneKind::flying) *gain(d.gains, key) = value;
    return;
  }
  if (key == "duration") {
    s.duration_s = value;
    return;
  }
  if (key == "collision_radius") {
    s.collision_radius_m = value;
    return;
  }
  if (netem::set_field(s.links.default_link, key, value)) {
    for (auto& [pair, cfg] : s.links.overrides) netem::set_field(cfg, key, value);
    return;
  }
  if (key == "seed") throw SweepError("seed", "not a sweep key: use --seeds N (run seeds are seed + 0..N-1)");
  throw SweepError(std::string(key), "unknown sweep key (known: kp, kv, k_avoid, drones[ID].kp|kv|k_avoid, "
                                     "duration, collision_radius, and the link keys of docs/NETEM.md: delay, loss, ...)");
}

std::vector<std::string> key_names() {
  std::vector<std::string> k{"kp", "kv", "k_avoid", "drones[ID].kp", "drones[ID].kv", "drones[ID].k_avoid",
                             "duration", "collision_radius"};
  for (const auto& n : netem::sweep_keys()) k.push_back(n);
  return k;
}

}  // namespace swarmsim::sweep
