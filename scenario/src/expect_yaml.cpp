#include "expect_yaml.hpp"

#include <algorithm>
#include <limits>
#include <utility>

namespace swarmsim::detail {

namespace {

const char* const kAxes[3] = {"x", "y", "z"};

const std::vector<std::string>& top_keys() {
  static const std::vector<std::string> k{
      "collision", "min_distance_at_least", "pairs", "final_position_error_below", "first_reach_at_most",
      "rms_modified_at_most", "max_tilt_at_most", "thrust_within", "drones", "sanity_at_most", "whole", "status", "links"};
  return k;
}
const std::vector<std::string>& drone_keys() {
  static const std::vector<std::string> k{"id", "final_position_error_below", "first_reach_at_most",
                                          "rms_modified_at_most", "max_tilt_at_most", "thrust_within"};
  return k;
}

std::string listed(const std::vector<std::string>& names) {
  std::string t;
  for (const std::string& n : names) t += (t.empty() ? "" : ", ") + n;
  return t;
}

// Every key of m is one of `valid`; an unknown one is named with the valid ones (before any is read,
// so a misspelt key is reported as such, not as a missing one).
void only_keys(const YamlMap& m, const std::vector<std::string>& valid, const std::string& hint = "") {
  for (const auto& kv : m.self()) {
    const std::string k = kv.first.Scalar();
    if (std::find(valid.begin(), valid.end(), k) == valid.end())
      m.fail_at(kv.first, k, "unknown key" + hint + "; valid: " + listed(valid));
  }
}

DroneId drone_id(YamlMap& m, const std::string& key) {
  return DroneId(m.integer(key, std::nullopt, 0, kMaxDroneId));
}

// {x: v, y: v, z: v} (one or more axes), each >= 0.
std::array<std::optional<double>, 3> per_axis(YamlMap& parent, const std::string& key) {
  YamlMap m = parent.map(key);
  only_keys(m, {"x", "y", "z"});
  std::array<std::optional<double>, 3> out;
  for (int k = 0; k < 3; ++k)
    if (m.has(kAxes[k])) out[k] = m.number(kAxes[k], std::nullopt, 0.0);
  if (!out[0] && !out[1] && !out[2]) parent.fail(key, "give at least one of x, y, z");
  return out;
}

// The per-drone keys of `m` (the section's own or one `drones:` entry).
void read_drone(YamlMap& m, DroneExpect& d) {
  if (m.has("final_position_error_below"))
    d.final_position_error_below_m = m.number("final_position_error_below", std::nullopt, 0.0);
  if (m.has("first_reach_at_most")) d.first_reach_at_most_s = per_axis(m, "first_reach_at_most");
  if (m.has("rms_modified_at_most")) d.rms_modified_at_most_m = per_axis(m, "rms_modified_at_most");
  if (m.has("max_tilt_at_most")) d.max_tilt_at_most_deg = m.number("max_tilt_at_most", std::nullopt, 0.0, 180.0);
  if (m.has("thrust_within")) {
    const std::vector<double> r = m.numbers("thrust_within", 2);
    if (r[0] > r[1]) m.fail("thrust_within", "expected [lo, hi] with lo <= hi [N]");
    d.thrust_within_N = std::array<double, 2>{r[0], r[1]};
  }
}

std::vector<std::string> read_status(YamlMap& m) {
  const YAML::Node n = m.node("status");
  std::vector<std::string> out;
  const auto one = [&](const YAML::Node& s) {
    const std::string v = s.IsScalar() ? s.Scalar() : "";
    if (std::find(verdict_status_names().begin(), verdict_status_names().end(), v) == verdict_status_names().end())
      m.fail_at(s, "status", "expected one of " + listed(verdict_status_names()) + " (or a list of them)");
    if (std::find(out.begin(), out.end(), v) != out.end()) m.fail_at(s, "status", "'" + v + "' is listed twice");
    out.push_back(v);
  };
  if (n.IsSequence()) {
    if (n.size() == 0) m.fail_at(n, "status", "an empty list: give at least one status");
    for (std::size_t i = 0; i < n.size(); ++i) one(n[i]);
  } else {
    one(n);
  }
  return out;
}

void write_drone(std::ostream& os, const DroneExpect& d, const std::string& indent) {
  const auto line = [&](const std::string& text) { os << indent << text << "\n"; };
  if (d.final_position_error_below_m)
    line("final_position_error_below: " + format_number(*d.final_position_error_below_m) + "  # [m]");
  const auto axes = [&](const char* key, const std::array<std::optional<double>, 3>& v, const char* unit) {
    if (!v[0] && !v[1] && !v[2]) return;
    std::string t;
    for (int k = 0; k < 3; ++k)
      if (v[k]) t += std::string(t.empty() ? "" : ", ") + kAxes[k] + ": " + format_number(*v[k]);
    line(std::string(key) + ": {" + t + "}  # [" + unit + "]");
  };
  axes("first_reach_at_most", d.first_reach_at_most_s, "s");
  axes("rms_modified_at_most", d.rms_modified_at_most_m, "m");
  if (d.max_tilt_at_most_deg) line("max_tilt_at_most: " + format_number(*d.max_tilt_at_most_deg) + "  # [deg]");
  if (d.thrust_within_N)
    line("thrust_within: [" + format_number((*d.thrust_within_N)[0]) + ", " + format_number((*d.thrust_within_N)[1]) +
         "]  # [N]");
}

}  // namespace

Expectations read_expect(YamlMap m) {
  for (const char* old : {"sane", "run_status"})  // keys of metrics.json before its verdict
    if (m.has(old))
      m.fail(old, "no longer a key: metrics.json's verdict replaced it (status, sanity_at_most); valid: " + listed(top_keys()));
  only_keys(m, top_keys());
  Expectations e;
  if (m.has("collision")) e.collision = m.boolean("collision");
  if (m.has("min_distance_at_least")) e.min_distance_at_least_m = m.number("min_distance_at_least", std::nullopt, 0.0);
  read_drone(m, e.every_drone);
  if (m.has("drones")) {
    const YAML::Node list = m.node("drones");
    if (!list.IsSequence()) m.fail_at(list, "drones", "expected a list of {id: ID, <per-drone keys>}");
    for (std::size_t i = 0; i < list.size(); ++i) {
      YamlMap d(list[i], m.file(), m.key_path("drones") + "[" + std::to_string(i) + "]");
      only_keys(d, drone_keys());
      DroneExpect de;
      de.id = drone_id(d, "id");
      read_drone(d, de);
      if (de.empty()) d.fail("id", "give at least one bound besides id (" + listed(drone_keys()) + ")");
      d.finish();
      e.drones.push_back(de);
    }
  }
  if (m.has("sanity_at_most")) {
    YamlMap s = m.map("sanity_at_most");
    only_keys(s, sanity_count_names());
    for (const std::string& k : sanity_count_names())
      if (s.has(k)) e.sanity_at_most[k] = s.integer(k, std::nullopt, 0);
    if (e.sanity_at_most.empty()) m.fail("sanity_at_most", "give at least one count: " + listed(sanity_count_names()));
  }
  if (m.has("whole")) e.whole = m.boolean("whole");
  if (m.has("status")) e.status = read_status(m);
  if (m.has("pairs")) {
    const YAML::Node list = m.node("pairs");
    if (!list.IsSequence()) m.fail_at(list, "pairs", "expected a list of {pair: [ID, ID], min_distance_at_least: X}");
    for (std::size_t i = 0; i < list.size(); ++i) {
      YamlMap p(list[i], m.file(), m.key_path("pairs") + "[" + std::to_string(i) + "]");
      only_keys(p, {"pair", "min_distance_at_least"});
      const std::vector<double> ids = p.numbers("pair", 2);
      PairExpect pe;
      for (int k = 0; k < 2; ++k)
        if (!(ids[k] >= 0 && ids[k] <= kMaxDroneId && ids[k] == double(DroneId(ids[k]))))
          p.fail("pair", "expected two drone ids (integers in [0, " + std::to_string(kMaxDroneId) + "])");
      pe.a = DroneId(ids[0]);
      pe.b = DroneId(ids[1]);
      if (pe.a == pe.b) p.fail("pair", "a pair is two different drones");
      pe.min_distance_at_least_m = p.number("min_distance_at_least", std::nullopt, 0.0);
      p.finish();
      e.pairs.push_back(pe);
    }
  }
  if (m.has("links")) {
    const YAML::Node list = m.node("links");
    if (!list.IsSequence()) m.fail_at(list, "links", "expected a list of {from, to, stat, at_least, at_most}");
    for (std::size_t i = 0; i < list.size(); ++i) {
      YamlMap l(list[i], m.file(), m.key_path("links") + "[" + std::to_string(i) + "]");
      only_keys(l, {"from", "to", "stat", "at_least", "at_most"});
      LinkExpect le;
      if (l.has("from") != l.has("to")) l.fail(l.has("from") ? "from" : "to", "give from and to (one link) or neither (every link)");
      if (l.has("from")) {
        le.every = false;
        le.from = drone_id(l, "from");
        le.to = drone_id(l, "to");
        if (le.from == le.to) l.fail("to", "a link joins two different drones");
      }
      le.stat = l.choice("stat", link_stat_names());
      if (l.has("at_least")) le.at_least = l.number("at_least");
      if (l.has("at_most")) le.at_most = l.number("at_most");
      if (!le.at_least && !le.at_most) l.fail("stat", "give at_least, at_most or both");
      if (le.at_least && le.at_most && *le.at_least > *le.at_most) l.fail("at_most", "must be >= at_least");
      l.finish();
      e.links.push_back(le);
    }
  }
  m.finish();
  if (e.empty()) {
    const YAML::Mark mk = m.self().Mark();
    throw ScenarioError(m.file(), mk.line + 1, mk.column + 1, m.path(),
                        "empty (give at least one expectation or leave the section out)");
  }
  return e;
}

void write_expect(std::ostream& os, const Expectations& e) {
  if (e.empty()) return;
  os << "expect:\n";
  if (e.collision) os << "  collision: " << (*e.collision ? "true" : "false") << "\n";
  if (e.min_distance_at_least_m) os << "  min_distance_at_least: " << format_number(*e.min_distance_at_least_m) << "  # [m]\n";
  if (!e.pairs.empty()) {
    os << "  pairs:\n";
    for (const PairExpect& p : e.pairs)
      os << "    - {pair: [" << p.a << ", " << p.b << "], min_distance_at_least: " << format_number(p.min_distance_at_least_m)
         << "}\n";
  }
  write_drone(os, e.every_drone, "  ");
  if (!e.drones.empty()) {
    os << "  drones:\n";
    for (const DroneExpect& d : e.drones) {
      os << "    - id: " << d.id << "\n";
      write_drone(os, d, "      ");
    }
  }
  if (!e.sanity_at_most.empty()) {
    os << "  sanity_at_most: {";
    bool first = true;
    for (const std::string& k : sanity_count_names())  // in the documented order
      if (const auto it = e.sanity_at_most.find(k); it != e.sanity_at_most.end())
        os << (std::exchange(first, false) ? "" : ", ") << k << ": " << it->second;
    os << "}\n";
  }
  if (e.whole) os << "  whole: " << (*e.whole ? "true" : "false") << "\n";
  if (!e.status.empty()) {
    os << "  status: [";
    for (std::size_t i = 0; i < e.status.size(); ++i) os << (i ? ", " : "") << e.status[i];
    os << "]\n";
  }
  if (!e.links.empty()) {
    os << "  links:\n";
    for (const LinkExpect& l : e.links) {
      os << "    - {";
      if (!l.every) os << "from: " << l.from << ", to: " << l.to << ", ";
      os << "stat: " << l.stat;
      if (l.at_least) os << ", at_least: " << format_number(*l.at_least);
      if (l.at_most) os << ", at_most: " << format_number(*l.at_most);
      os << "}\n";
    }
  }
}

void check_expect(const Scenario& s, const ValidationFailure& fail) {
  const auto find = [&s](DroneId id) {
    return std::find_if(s.drones.begin(), s.drones.end(), [id](const DroneSpec& d) { return d.id == id; });
  };
  for (std::size_t i = 0; i < s.expect.pairs.size(); ++i)
    for (const DroneId id : {s.expect.pairs[i].a, s.expect.pairs[i].b})
      if (find(id) == s.drones.end())
        fail("expect.pairs[" + std::to_string(i) + "].pair", "no drone with id " + std::to_string(id), "");
  const auto flying = [&](DroneId id, const std::string& key, const std::string& what) {
    const auto d = find(id);
    if (d == s.drones.end()) fail(key, "no drone with id " + std::to_string(id), "");
    if (d->kind != DroneKind::flying) fail(key, "drone " + std::to_string(id) + " is virtual: it has no " + what, "");
  };
  for (std::size_t i = 0; i < s.expect.drones.size(); ++i) {
    const std::string key = "expect.drones[" + std::to_string(i) + "].id";
    flying(s.expect.drones[i].id, key, "flight to bound");
    for (std::size_t j = 0; j < i; ++j)
      if (s.expect.drones[j].id == s.expect.drones[i].id)
        fail(key, "drone " + std::to_string(s.expect.drones[i].id) + " is listed twice (merge the entries)", "");
  }
  for (std::size_t i = 0; i < s.expect.links.size(); ++i) {
    const LinkExpect& l = s.expect.links[i];
    if (l.every) continue;
    for (const auto& [end, id] : {std::pair<const char*, DroneId>{"from", l.from}, {"to", l.to}})
      flying(id, "expect.links[" + std::to_string(i) + "]." + end, "link");
  }
}

}  // namespace swarmsim::detail
