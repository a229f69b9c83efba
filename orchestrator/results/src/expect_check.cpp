#include "swarmsim/sim/expect_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace swarmsim::sim {

namespace {

using nlohmann::json;

std::string num(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

// A numeric field of a links.json entry by its dotted path, or a ratio of two; NaN if absent.
double link_stat(const json& l, const std::string& stat) {
  const auto field = [&l](const std::string& path) {
    const json* j = &l;
    std::size_t at = 0;
    while (true) {
      const auto dot = path.find('.', at);
      const std::string k = path.substr(at, dot == std::string::npos ? std::string::npos : dot - at);
      if (!j->is_object() || !j->contains(k)) return std::numeric_limits<double>::quiet_NaN();
      j = &(*j)[k];
      if (dot == std::string::npos) break;
      at = dot + 1;
    }
    return j->is_number() ? j->get<double>() : std::numeric_limits<double>::quiet_NaN();
  };
  if (stat == "delivered_fraction" || stat == "lost_fraction") {
    const double sent = field("sent");
    return sent > 0 ? field(stat == "delivered_fraction" ? "delivered" : "lost") / sent
                    : std::numeric_limits<double>::quiet_NaN();
  }
  return field(stat);
}

std::string bounds_text(const LinkExpect& l) {
  std::string t;
  if (l.at_least) t += ">= " + num(*l.at_least);
  if (l.at_most) t += std::string(t.empty() ? "" : " and ") + "<= " + num(*l.at_most);
  return t;
}

bool within(const LinkExpect& l, double v) {
  return !std::isnan(v) && (!l.at_least || v >= *l.at_least) && (!l.at_most || v <= *l.at_most);
}

std::string pair_text(const json& p) {
  return p.is_array() && p.size() == 2 ? p[0].dump() + "-" + p[1].dump() : p.dump();
}

}  // namespace

std::vector<ExpectCheck> check_expectations(const Expectations& e, const json& m, const LinksJson& links) {
  std::vector<ExpectCheck> out;
  if (e.collision) {
    const std::size_t n = m.value("collisions", json::array()).size();
    std::string first;
    if (n > 0) first = " (first: pair " + pair_text(m["collisions"][0].value("pair", json())) + " at t = " +
                       num(m["collisions"][0].value("t", 0.0)) + " s)";
    out.push_back({"collision", (n > 0) == *e.collision,
                   *e.collision ? "a collision (d_ij < 2 r)" : "no collision (d_ij >= 2 r throughout)",
                   std::to_string(n) + " collision episodes" + first});
  }
  if (e.min_distance_at_least_m) {
    const json& md = m.value("min_distance", json());
    ExpectCheck c{"min_distance_at_least", false, ">= " + num(*e.min_distance_at_least_m) + " m", "no pair (one drone)"};
    if (md.is_object() && md.contains("value") && md["value"].is_number()) {
      const double v = md["value"].get<double>();
      c.ok = v >= *e.min_distance_at_least_m;
      c.actual = num(v) + " m (pair " + pair_text(md.value("pair", json())) + " at t = " + num(md.value("t", 0.0)) + " s)";
    }
    out.push_back(c);
  }
  for (std::size_t i = 0; i < e.pairs.size(); ++i) {
    const PairExpect& p = e.pairs[i];
    ExpectCheck c{"pairs[" + std::to_string(i) + "]", false,
                  "d_" + std::to_string(p.a) + "," + std::to_string(p.b) + " >= " + num(p.min_distance_at_least_m) + " m",
                  "no such pair in min_distance_per_pair"};
    for (const json& q : m.value("min_distance_per_pair", json::array())) {
      const json& ids = q.value("pair", json());
      if (!(ids.is_array() && ids.size() == 2)) continue;
      const auto a = ids[0].get<DroneId>(), b = ids[1].get<DroneId>();
      if (!((a == p.a && b == p.b) || (a == p.b && b == p.a))) continue;
      const double v = q.value("value", std::numeric_limits<double>::quiet_NaN());
      c.ok = v >= p.min_distance_at_least_m;
      c.actual = num(v) + " m at t = " + num(q.value("t", 0.0)) + " s";
    }
    out.push_back(c);
  }
  if (e.final_position_error_below_m) {
    double worst = -1.0;
    DroneId who = 0;
    bool all = true;
    for (const json& d : m.value("drones", json::array())) {
      const json& v = d.value("final_position_error", json());
      if (!v.is_number()) {
        all = false;
        continue;
      }
      if (v.get<double>() > worst) worst = v.get<double>(), who = d.value("id", DroneId(0));
    }
    ExpectCheck c{"final_position_error_below", all && worst >= 0 && worst < *e.final_position_error_below_m,
                  "< " + num(*e.final_position_error_below_m) + " m for every flying drone", ""};
    c.actual = worst < 0 ? "no flying drone" : "largest " + num(worst) + " m (drone " + std::to_string(who) + ")";
    if (!all) c.actual += "; a drone has no final error";
    out.push_back(c);
  }
  if (e.sane) {
    const std::size_t n = m.contains("sanity") ? m["sanity"].value("events", json::array()).size() : 0;
    std::string kinds;
    if (n > 0) {
      const json counts = m["sanity"].value("counts", json::object());
      for (const auto& [k, v] : counts.items()) kinds += (kinds.empty() ? " (" : ", ") + k;
    }
    if (!kinds.empty()) kinds += ")";
    out.push_back({"sane", (n == 0) == *e.sane, *e.sane ? "no sanity event" : "a sanity event",
                   std::to_string(n) + " sanity events" + kinds});
  }
  if (e.run_status) {
    const std::string got = m.contains("verdict") ? m["verdict"].value("status", std::string("(none)")) : "(none)";
    out.push_back({"run_status", got == *e.run_status, *e.run_status, got});
  }
  for (std::size_t i = 0; i < e.links.size(); ++i) {
    const LinkExpect& l = e.links[i];
    ExpectCheck c{"links[" + std::to_string(i) + "]", true, "", ""};
    c.expected = (l.every ? "every link: " : "link " + std::to_string(l.from) + " -> " + std::to_string(l.to) + ": ") +
                 l.stat + " " + bounds_text(l);
    std::size_t seen = 0;
    std::string worst;
    links.for_each([&](const json& x) {
      if (!l.every && !(x.value("from", -1) == l.from && x.value("to", -1) == l.to)) return;
      ++seen;
      const double v = link_stat(x, l.stat);
      if (!within(l, v)) {
        c.ok = false;
        if (worst.empty())
          worst = std::to_string(x.value("from", -1)) + " -> " + std::to_string(x.value("to", -1)) + ": " +
                  (std::isnan(v) ? std::string("not available") : num(v));
      } else if (!l.every) {
        c.actual = num(v);
      }
    });
    if (seen == 0) c.ok = false, c.actual = l.every ? "no links in the run" : "no such link in links.json";
    else if (!c.ok) c.actual = worst;
    else if (l.every) c.actual = "all " + std::to_string(seen) + " links within";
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
