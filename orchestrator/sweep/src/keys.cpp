#include "swarmsim/sweep/keys.hpp"

#include <algorithm>
#include <charconv>
#include <optional>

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

// "links[FROMtoTO].FIELD" -> (FROM, TO, FIELD); nullopt if `key` is not of that form.
struct LinkKey {
  DroneId from = 0, to = 0;
  std::string_view field;
};
std::optional<LinkKey> parse_link_key(std::string_view key) {
  if (key.substr(0, 6) != "links[") return std::nullopt;
  const auto close = key.find(']');
  const auto sep = key.find("to", 6);
  if (close == std::string_view::npos || sep == std::string_view::npos || sep > close || close + 2 > key.size() ||
      key[close + 1] != '.')
    return std::nullopt;
  LinkKey k;
  const auto id = [](std::string_view t, DroneId& out) {
    const auto r = std::from_chars(t.data(), t.data() + t.size(), out);
    return !t.empty() && r.ec == std::errc() && r.ptr == t.data() + t.size();
  };
  if (!id(key.substr(6, sep - 6), k.from) || !id(key.substr(sep + 2, close - sep - 2), k.to)) return std::nullopt;
  k.field = key.substr(close + 2);
  return k;
}

// One directed link's field: the override of (from, to), made from the default link if it has none.
void apply_link_key(Scenario& s, std::string_view key, const LinkKey& k, double value) {
  const std::string name(key);
  const auto sweepable = netem::sweep_keys();
  if (std::find(sweepable.begin(), sweepable.end(), k.field) == sweepable.end())
    throw SweepError(name, "unknown link key '" + std::string(k.field) + "' (the link keys of docs/NETEM.md: delay, loss, ...)");
  if (k.from == k.to) throw SweepError(name, "a link joins two different drones");
  for (const DroneId id : {k.from, k.to}) {
    const auto d = std::find_if(s.drones.begin(), s.drones.end(), [id](const DroneSpec& x) { return x.id == id; });
    if (d == s.drones.end()) throw SweepError(name, "no drone with id " + std::to_string(id) + " in scenario '" + s.name + "'");
    if (d->kind != DroneKind::flying) throw SweepError(name, "drone " + std::to_string(id) + " is virtual: it has no link");
  }
  const auto it = s.links.overrides.try_emplace({k.from, k.to}, s.links.default_link).first;
  netem::set_field(it->second, k.field, value);
}

}  // namespace

bool is_sweep_key(std::string_view key) {
  if (key == "kp" || key == "kv" || key == "k_avoid" || key == "duration" || key == "collision_radius") return true;
  if (key.substr(0, 7) == "drones[") {  // drones[ID].GAIN; any other drones[I]... is a path in the file
    const auto close = key.find(']');
    PositionGains g;
    return close != std::string_view::npos && key.substr(close, 2) == "]." && gain(g, key.substr(close + 2));
  }
  if (parse_link_key(key)) return true;
  const auto& link = netem::sweep_keys();
  return std::find(link.begin(), link.end(), key) != link.end();
}

void apply_key(Scenario& s, std::string_view key, double value) {
  if (key.substr(0, 7) == "drones[") return apply_drone_key(s, key, value);
  if (const auto link = parse_link_key(key)) return apply_link_key(s, key, *link, value);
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
                                     "duration, collision_radius, the link keys of docs/NETEM.md: delay, loss, ..., and "
                                     "links[FROMtoTO].<link key>)");
}

std::vector<std::string> key_names() {
  std::vector<std::string> k{"kp", "kv", "k_avoid", "drones[ID].kp", "drones[ID].kv", "drones[ID].k_avoid",
                             "duration", "collision_radius"};
  for (const auto& n : netem::sweep_keys()) k.push_back(n);
  k.push_back("links[FROMtoTO].<link key>");
  return k;
}

void apply_keys(Scenario& s, const std::vector<std::pair<std::string, double>>& keys) {
  for (int per_link = 0; per_link < 2; ++per_link)
    for (const auto& [key, value] : keys)
      if (bool(parse_link_key(key)) == bool(per_link)) apply_key(s, key, value);
}

}  // namespace swarmsim::sweep
