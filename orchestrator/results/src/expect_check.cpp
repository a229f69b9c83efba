#include "swarmsim/sim/expect_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <unordered_map>

#include <fmt/format.h>

#include "swarmsim/sim/verdict.hpp"

namespace swarmsim::sim {

namespace {

using nlohmann::json;

const char* const kAxes[3] = {"x", "y", "z"};

// The shortest text that reads back as v (a bound and a figure that differ never print alike).
std::string num(double v) { return fmt::format("{}", v); }

// A figure of metrics.json or links.json: a finite number, or none (absent, null - the written form
// of NaN and infinity - or non-finite in memory): the same either way, so a check on the metrics in
// memory says what one on the written file says.
std::optional<double> finite(const json& j) {
  if (!j.is_number()) return std::nullopt;
  const double v = j.get<double>();
  return std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
}
std::optional<double> finite_at(const json& j, const std::string& key) {
  return j.is_object() && j.contains(key) ? finite(j[key]) : std::nullopt;
}

std::string pair_text(const json& p) {
  return p.is_array() && p.size() == 2 ? p[0].dump() + "-" + p[1].dump() : p.dump();
}

// Drones with a non-finite state at some tick (metrics.json sanity events): their distances from then
// on are not numbers, so no distance bound can be said to hold.
std::vector<DroneId> non_finite_drones(const json& m) {
  std::vector<DroneId> ids;
  const json& sanity = m.value("sanity", json::object());
  for (const json& ev : sanity.value("events", json::array()))
    if (ev.value("event", "") == "non_finite_state" && ev.contains("id") && ev["id"].is_number_integer())
      ids.push_back(ev["id"].get<DroneId>());
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  return ids;
}
std::string ids_text(const std::vector<DroneId>& ids) {
  std::string t;
  for (const DroneId id : ids) t += (t.empty() ? "" : ", ") + std::to_string(id);
  return t;
}

// A numeric field of a links.json entry by its dotted path, or a ratio of two; none if absent,
// non-finite, or an empty statistic (a latency of a link that delivered nothing, an age of one never read
// from a sample, a ratio of a link that sent nothing) - which says nothing about the link and must not pass.
struct LinkFigure {
  std::optional<double> value;
  std::string why_none;  // when there is no value
};
LinkFigure link_stat(const json& l, const std::string& stat) {
  const auto field = [&l](const std::string& path) -> std::optional<double> {
    const json* j = &l;
    std::size_t at = 0;
    while (true) {
      const auto dot = path.find('.', at);
      const std::string k = path.substr(at, dot == std::string::npos ? std::string::npos : dot - at);
      if (!j->is_object() || !j->contains(k)) return std::nullopt;
      j = &(*j)[k];
      if (dot == std::string::npos) break;
      at = dot + 1;
    }
    return finite(*j);
  };
  const auto count = [&](const std::string& path) { return field(path).value_or(0.0); };
  if (stat.rfind("latency_s.", 0) == 0 && count("delivered") <= 0) return {std::nullopt, "empty (nothing delivered)"};
  if (stat.rfind("age_used_s.", 0) == 0 && count("reads.total") - count("reads.no_data") <= 0)
    return {std::nullopt, "empty (no read from a sample)"};
  if (stat == "delivered_fraction" || stat == "lost_fraction") {
    const double sent = count("sent");
    if (sent <= 0) return {std::nullopt, "empty (nothing sent)"};
    const auto part = field(stat == "delivered_fraction" ? "delivered" : "lost");
    if (!part) return {std::nullopt, "not available"};
    return {*part / sent, ""};
  }
  const auto v = field(stat);
  return {v, v ? "" : "not available"};
}

std::string bounds_text(const LinkExpect& l) {
  std::string t;
  if (l.at_least) t += ">= " + num(*l.at_least);
  if (l.at_most) t += std::string(t.empty() ? "" : " and ") + "<= " + num(*l.at_most);
  return t;
}

bool within(const LinkExpect& l, double v) { return (!l.at_least || v >= *l.at_least) && (!l.at_most || v <= *l.at_most); }

// One per-drone bound over a set of drones: each drone's figure (none: not in metrics.json or not
// finite) and whether it holds; the check passes when it holds for every one of them.
struct DroneBound {
  ExpectCheck c;
  std::vector<std::string> failing;
  std::optional<double> worst;  // of the figures that hold: the one nearest the bound
  DroneId worst_id = 0;
  std::size_t checked = 0;

  // `worse(a, b)`: a is nearer the bound than b.
  template <class Worse>
  void add(DroneId id, std::optional<double> v, bool holds, const std::string& unit, Worse worse) {
    ++checked;
    if (!v) {
      failing.push_back("drone " + std::to_string(id) + ": none (absent or not finite)");
    } else if (!holds) {
      failing.push_back("drone " + std::to_string(id) + ": " + num(*v) + unit);
    } else if (!worst || worse(*v, *worst)) {
      worst = v;
      worst_id = id;
    }
  }
  ExpectCheck finish(const std::string& unit, const char* worst_word) {
    c.ok = failing.empty() && checked > 0;
    if (checked == 0) c.actual = "no flying drone";
    else if (!failing.empty())
      c.actual = failing.front() + (failing.size() > 1 ? " (and " + std::to_string(failing.size() - 1) + " more)" : "");
    else c.actual = std::string(worst_word) + " " + num(*worst) + unit + " (drone " + std::to_string(worst_id) + ")";
    return c;
  }
};

void check_drones(const DroneExpect& d, const std::string& prefix, const std::vector<DroneId>& ids,
                  const std::unordered_map<DroneId, const json*>& entries, std::vector<ExpectCheck>& out) {
  const std::string who = prefix.empty() ? " for every flying drone" : "";
  const auto entry = [&](DroneId id) -> const json& {
    static const json none = json::object();
    const auto it = entries.find(id);
    return it == entries.end() ? none : *it->second;
  };
  const auto larger = [](double a, double b) { return a > b; };
  const auto upper = [&](const std::string& key, double bound, bool strict, const std::string& unit,
                         const auto& figure) {
    DroneBound b;
    b.c = {prefix + key, false, (strict ? "< " : "<= ") + num(bound) + unit + who, ""};
    for (const DroneId id : ids) {
      const std::optional<double> v = figure(entry(id));
      b.add(id, v, v && (strict ? *v < bound : *v <= bound), unit, larger);
    }
    out.push_back(b.finish(unit, "largest"));
  };
  if (d.final_position_error_below_m)
    upper("final_position_error_below", *d.final_position_error_below_m, true, " m",
          [](const json& e) { return finite_at(e, "final_position_error"); });
  for (int k = 0; k < 3; ++k) {
    if (d.first_reach_at_most_s[k])
      upper(std::string("first_reach_at_most.") + kAxes[k], *d.first_reach_at_most_s[k], false, " s",
            [k](const json& e) { return finite_at(e.value("first_reach_time", json::object()), kAxes[k]); });
    if (d.rms_modified_at_most_m[k])
      upper(std::string("rms_modified_at_most.") + kAxes[k], *d.rms_modified_at_most_m[k], false, " m",
            [k](const json& e) { return finite_at(e.value("rms_modified", json::object()), kAxes[k]); });
  }
  if (d.max_tilt_at_most_deg)
    upper("max_tilt_at_most", *d.max_tilt_at_most_deg, false, " deg",
          [](const json& e) { return finite_at(e, "max_tilt_deg"); });
  if (d.thrust_within_N) {
    const auto [lo, hi] = *d.thrust_within_N;
    ExpectCheck c{prefix + "thrust_within", true, "thrust in [" + num(lo) + ", " + num(hi) + "] N" + who, ""};
    std::vector<std::string> failing;
    double seen_lo = std::numeric_limits<double>::infinity(), seen_hi = -seen_lo;
    for (const DroneId id : ids) {
      const json& r = entry(id).value("thrust_range_N", json());
      const std::optional<double> f_lo = r.is_array() && r.size() == 2 ? finite(r[0]) : std::nullopt;
      const std::optional<double> f_hi = r.is_array() && r.size() == 2 ? finite(r[1]) : std::nullopt;
      if (!f_lo || !f_hi) failing.push_back("drone " + std::to_string(id) + ": none (absent or not finite)");
      else if (*f_lo < lo || *f_hi > hi)
        failing.push_back("drone " + std::to_string(id) + ": [" + num(*f_lo) + ", " + num(*f_hi) + "] N");
      else seen_lo = std::min(seen_lo, *f_lo), seen_hi = std::max(seen_hi, *f_hi);
    }
    c.ok = failing.empty() && !ids.empty();
    if (ids.empty()) c.actual = "no flying drone";
    else if (!failing.empty())
      c.actual = failing.front() + (failing.size() > 1 ? " (and " + std::to_string(failing.size() - 1) + " more)" : "");
    else c.actual = "[" + num(seen_lo) + ", " + num(seen_hi) + "] N";
    out.push_back(c);
  }
}

std::string reasons_text(const RunVerdict& v) {
  std::string t;
  for (const std::string& r : v.reasons) t += (t.empty() ? "" : "; ") + r;
  return t;
}

}  // namespace

std::vector<ExpectCheck> check_expectations(const Scenario& s, const json& m, const LinksJson& links) {
  const Expectations& e = s.expect;
  std::vector<ExpectCheck> out;
  RunVerdict v;
  try {
    v = verdict_from_json(m);
  } catch (const std::exception& x) {  // every other figure's meaning depends on it
    out.push_back({"verdict", false, "metrics.json with its verdict", x.what()});
    return out;
  }
  std::vector<DroneId> flying;
  for (const DroneSpec& d : s.drones)
    if (d.kind == DroneKind::flying) flying.push_back(d.id);
  const std::vector<DroneId> non_finite = non_finite_drones(m);
  const std::string not_numbers =
      non_finite.empty() ? "" : "distances not finite: drone " + ids_text(non_finite) + " had a non-finite state";

  if (!e.whole && e.status.empty())  // the default: a fragment of a run shows nothing about the whole
    out.push_back({"whole", v.whole, "a whole run (implied; give whole: false or status: to accept one that is not)",
                   v.whole ? "whole" : reasons_text(v)});
  if (e.whole)
    out.push_back({"whole", v.whole == *e.whole, *e.whole ? "a whole run" : "a run that is not whole",
                   (v.whole ? "whole" : "not whole: " + reasons_text(v)) + " (" + std::to_string(v.ticks_recorded) +
                       " of " + std::to_string(v.ticks_planned) + " ticks recorded)"});
  if (!e.status.empty()) {
    std::string want;
    for (const std::string& st : e.status) want += (want.empty() ? "" : " or ") + st;
    const bool ok = std::find(e.status.begin(), e.status.end(), v.status) != e.status.end();
    out.push_back({"status", ok, "verdict " + want, v.status + (v.reasons.empty() ? "" : " (" + reasons_text(v) + ")")});
  }
  if (e.collision) {
    const json& cols = m.value("collisions", json::array());
    std::string first;
    if (v.collisions > 0 && cols.is_array() && !cols.empty())
      first = " (first: pair " + pair_text(cols[0].value("pair", json())) + " at t = " +
              (finite_at(cols[0], "t") ? num(*finite_at(cols[0], "t")) : "?") + " s)";
    ExpectCheck c{"collision", (v.collisions > 0) == *e.collision,
                  *e.collision ? "a collision (d_ij < 2 r)" : "no collision (d_ij >= 2 r throughout)",
                  std::to_string(v.collisions) + " collision episodes" + first};
    if (!*e.collision && !not_numbers.empty()) c.ok = false, c.actual += "; " + not_numbers;
    out.push_back(c);
  }
  if (e.min_distance_at_least_m) {
    const json& md = m.value("min_distance", json());
    ExpectCheck c{"min_distance_at_least", false, ">= " + num(*e.min_distance_at_least_m) + " m", "no pair (one drone)"};
    if (const auto d = finite_at(md, "value")) {
      c.ok = *d >= *e.min_distance_at_least_m;
      c.actual = num(*d) + " m (pair " + pair_text(md.value("pair", json())) + " at t = " +
                 (finite_at(md, "t") ? num(*finite_at(md, "t")) : "?") + " s)";
    } else if (s.drones.size() > 1) {
      c.actual = "no finite distance";
    }
    if (!not_numbers.empty()) c.ok = false, c.actual += "; " + not_numbers;
    out.push_back(c);
  }
  for (std::size_t i = 0; i < e.pairs.size(); ++i) {
    const PairExpect& p = e.pairs[i];
    ExpectCheck c{"pairs[" + std::to_string(i) + "]", false,
                  "d_" + std::to_string(p.a) + "," + std::to_string(p.b) + " >= " + num(p.min_distance_at_least_m) + " m",
                  "no such pair in min_distance_per_pair"};
    for (const json& q : m.value("min_distance_per_pair", json::array())) {
      const json& ids = q.value("pair", json());
      if (!(ids.is_array() && ids.size() == 2 && ids[0].is_number_integer() && ids[1].is_number_integer())) continue;
      const auto a = ids[0].get<DroneId>(), b = ids[1].get<DroneId>();
      if (!((a == p.a && b == p.b) || (a == p.b && b == p.a))) continue;
      const auto d = finite_at(q, "value");
      c.ok = d && *d >= p.min_distance_at_least_m;
      c.actual = d ? num(*d) + " m at t = " + (finite_at(q, "t") ? num(*finite_at(q, "t")) : "?") + " s" : "not finite";
    }
    for (const DroneId id : {p.a, p.b})
      if (std::binary_search(non_finite.begin(), non_finite.end(), id))
        c.ok = false, c.actual += "; drone " + std::to_string(id) + " had a non-finite state";
    out.push_back(c);
  }
  std::unordered_map<DroneId, const json*> entries;
  const json& drones = m.value("drones", json::array());
  for (const json& d : drones)
    if (d.is_object() && d.contains("id") && d["id"].is_number_integer()) entries.emplace(d["id"].get<DroneId>(), &d);
  check_drones(e.every_drone, "", flying, entries, out);
  for (std::size_t i = 0; i < e.drones.size(); ++i)
    check_drones(e.drones[i], "drones[" + std::to_string(i) + "].", {e.drones[i].id}, entries, out);
  for (const auto& [name, most] : e.sanity_at_most) {
    std::optional<std::int64_t> n;
    if (name == "left_physics") n = v.left_physics;
    else if (name == "beyond_actuator_limits") n = v.beyond_actuator_limits;
    else if (name == "controller_degraded") n = v.controller_degraded;
    else if (const json& counts = m.value("sanity", json::object()).value("counts", json::object());
             counts.contains(name) && counts[name].is_number_integer())
      n = counts[name].get<std::int64_t>();
    out.push_back({"sanity_at_most." + name, n && *n <= most, "<= " + std::to_string(most) + " episodes",
                   n ? std::to_string(*n) + " episodes" : "no such count in metrics.json"});
  }
  for (std::size_t i = 0; i < e.links.size(); ++i) {
    const LinkExpect& l = e.links[i];
    ExpectCheck c{"links[" + std::to_string(i) + "]", true, "", ""};
    c.expected = (l.every ? "every link: " : "link " + std::to_string(l.from) + " -> " + std::to_string(l.to) + ": ") +
                 l.stat + " " + bounds_text(l);
    // The directed links the run must account for: every one between its flying drones, or the one named.
    std::unordered_map<DroneId, std::size_t> index;
    for (std::size_t k = 0; k < flying.size(); ++k) index.emplace(flying[k], k);
    const std::size_t n = flying.size();
    std::vector<bool> seen(n * n, false);
    const auto slot = [&](const json& x) -> std::optional<std::size_t> {
      const auto f = index.find(x.value("from", DroneId(-1))), t = index.find(x.value("to", DroneId(-1)));
      if (f == index.end() || t == index.end() || f->second == t->second) return std::nullopt;
      return f->second * n + t->second;
    };
    std::size_t failed = 0;
    std::string first_failed;
    links.for_each([&](const json& x) {
      if (!l.every && !(x.value("from", DroneId(-1)) == l.from && x.value("to", DroneId(-1)) == l.to)) return;
      const auto at = slot(x);
      if (!at || seen[*at]) return;
      seen[*at] = true;
      const LinkFigure f = link_stat(x, l.stat);
      if (f.value && within(l, *f.value)) {
        if (!l.every) c.actual = num(*f.value);
        return;
      }
      if (failed++ == 0)
        first_failed = std::to_string(x.value("from", -1)) + " -> " + std::to_string(x.value("to", -1)) + ": " +
                       (f.value ? num(*f.value) : f.why_none);
    });
    std::size_t expected = 0, missing = 0;
    std::string first_missing;
    for (std::size_t a = 0; a < n; ++a)
      for (std::size_t b = 0; b < n; ++b) {
        if (a == b || (!l.every && !(flying[a] == l.from && flying[b] == l.to))) continue;
        ++expected;
        if (seen[a * n + b]) continue;
        if (missing++ == 0) first_missing = std::to_string(flying[a]) + " -> " + std::to_string(flying[b]);
      }
    c.ok = failed == 0 && missing == 0 && expected > 0;
    if (expected == 0) c.actual = "no links in the run";
    else if (failed > 0)
      c.actual = first_failed + (failed > 1 ? " (" + std::to_string(failed) + " links out of bounds)" : "");
    if (missing > 0)
      c.actual += std::string(c.actual.empty() ? "" : "; ") +
                  (l.every ? std::to_string(missing) + " of " + std::to_string(expected) +
                                 " links missing from links.json (first: " + first_missing + ")"
                           : "no such link in links.json");
    else if (c.ok && l.every) c.actual = "all " + std::to_string(expected) + " links within";
    out.push_back(c);
  }
  return out;
}

json expect_json(const std::vector<ExpectCheck>& checks) {
  json j;
  j["passed"] = std::all_of(checks.begin(), checks.end(), [](const ExpectCheck& c) { return c.ok; });
  j["checks"] = json::array();
  for (const ExpectCheck& c : checks)
    j["checks"].push_back({{"name", c.name}, {"ok", c.ok}, {"expected", c.expected}, {"actual", c.actual}});
  return j;
}

}  // namespace swarmsim::sim
