#include "expect_yaml.hpp"

#include <algorithm>
#include <limits>

namespace swarmsim::detail {

namespace {

DroneId drone_id(YamlMap& m, const std::string& key) {
  return DroneId(m.integer(key, std::nullopt, 0, kMaxDroneId));
}

}  // namespace

Expectations read_expect(YamlMap m) {
  Expectations e;
  if (m.has("collision")) e.collision = m.boolean("collision");
  if (m.has("min_distance_at_least")) e.min_distance_at_least_m = m.number("min_distance_at_least", std::nullopt, 0.0);
  if (m.has("final_position_error_below"))
    e.final_position_error_below_m = m.number("final_position_error_below", std::nullopt, 0.0);
  if (m.has("sane")) e.sane = m.boolean("sane");
  if (m.has("run_status")) e.run_status = m.choice("run_status", run_status_names());
  if (m.has("pairs")) {
    const YAML::Node list = m.node("pairs");
    if (!list.IsSequence()) m.fail_at(list, "pairs", "expected a list of {pair: [ID, ID], min_distance_at_least: X}");
    for (std::size_t i = 0; i < list.size(); ++i) {
      YamlMap p(list[i], m.file(), m.key_path("pairs") + "[" + std::to_string(i) + "]");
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
  if (e.final_position_error_below_m)
    os << "  final_position_error_below: " << format_number(*e.final_position_error_below_m) << "  # [m]\n";
  if (e.sane) os << "  sane: " << (*e.sane ? "true" : "false") << "\n";
  if (e.run_status) os << "  run_status: " << *e.run_status << "\n";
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
  for (std::size_t i = 0; i < s.expect.links.size(); ++i) {
    const LinkExpect& l = s.expect.links[i];
    if (l.every) continue;
    for (const auto& [end, id] : {std::pair<const char*, DroneId>{"from", l.from}, {"to", l.to}}) {
      const auto d = find(id);
      const std::string key = "expect.links[" + std::to_string(i) + "]." + end;
      if (d == s.drones.end()) fail(key, "no drone with id " + std::to_string(id), "");
      if (d->kind != DroneKind::flying) fail(key, "drone " + std::to_string(id) + " is virtual: it has no link", "");
    }
  }
  if (s.expect.run_status &&
      std::find(run_status_names().begin(), run_status_names().end(), *s.expect.run_status) == run_status_names().end())
    fail("expect.run_status", "unknown run_status '" + *s.expect.run_status + "'", "");
}

}  // namespace swarmsim::detail
