// The scenario's `agents:` section: what each agent believes and when it acts (docs/SCENARIO.md,
// docs/AGENT_MODEL.md). Every field off by default; an override starts from the default.
#include "swarmsim/scenario/agents_yaml.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>

#include "scenario_validate.hpp"
#include "swarmsim/scenario/setup.hpp"

namespace swarmsim {

namespace {
using detail::format_number;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMaxClockOffset_s = 3600.0;  // a clock more than an hour off is a typo

const std::vector<std::string> kCompensations = {"none", "extrapolate", "model"};

Compensation parse_compensation(const std::string& s) {
  return s == "extrapolate" ? Compensation::extrapolate : s == "model" ? Compensation::model : Compensation::none;
}

Vec3 non_negative_vec(YamlMap& m, const std::string& key, const Vec3& def, const std::string& unit) {
  const Vec3 v = m.vec3(key, def);
  if (!(v.minCoeff() >= 0.0)) m.fail(key, "components must be >= 0" + unit);
  return v;
}

AgentStart parse_start(YamlMap m, AgentStart st) {
  st.init_s = m.number("init", st.init_s, 0.0, kInf);
  st.gate = m.boolean("gate", st.gate);
  st.clock_offset_s = m.number("clock_offset", st.clock_offset_s, -kMaxClockOffset_s, kMaxClockOffset_s);
  m.finish();
  return st;
}

EstimateModel parse_estimate(YamlMap& parent, EstimateModel e) {
  const YAML::Node n = parent.node("estimate");
  if (n.IsScalar() && n.Scalar() == "none") return EstimateModel{};
  if (!n.IsMap()) parent.fail_at(n, "estimate", "expected a map or 'none'");
  YamlMap m(n, parent.file(), parent.key_path("estimate"));
  e.enabled = true;
  e.lag_s = non_negative_vec(m, "lag", e.lag_s, " s");
  e.bias_p_m = m.vec3("bias_p", e.bias_p_m);
  e.bias_v_mps = m.vec3("bias_v", e.bias_v_mps);
  e.noise_p_m = non_negative_vec(m, "noise_p", e.noise_p_m, " m");
  e.noise_v_mps = non_negative_vec(m, "noise_v", e.noise_v_mps, " m/s");
  e.flow_coupling = m.boolean("flow_coupling", e.flow_coupling);
  e.min_height_m = m.number("min_height", e.min_height_m, 1e-6, kInf);
  m.finish();
  return e;
}

AgentModel parse_model(YamlMap& m, AgentModel a) {
  if (m.has("compensation")) a.compensation = parse_compensation(m.choice("compensation", kCompensations));
  if (m.has("start")) a.start = parse_start(m.map("start"), a.start);
  if (m.has("estimate")) a.estimate = parse_estimate(m, a.estimate);
  return a;
}

std::string vec(const Vec3& v) {
  return "[" + format_number(v.x()) + ", " + format_number(v.y()) + ", " + format_number(v.z()) + "]";
}

void write_model(std::ostream& os, const AgentModel& a, const std::string& indent) {
  os << indent << "compensation: " << to_string(a.compensation) << "\n";
  os << indent << "start: {init: " << format_number(a.start.init_s) << ", gate: " << (a.start.gate ? "true" : "false")
     << ", clock_offset: " << format_number(a.start.clock_offset_s) << "}  # [s], -, [s]\n";
  const EstimateModel& e = a.estimate;
  if (!e.enabled) {
    os << indent << "estimate: none\n";
    return;
  }
  os << indent << "estimate:\n";
  os << indent << "  lag: " << vec(e.lag_s) << "  # [s] W\n";
  os << indent << "  bias_p: " << vec(e.bias_p_m) << "  # [m] W\n";
  os << indent << "  bias_v: " << vec(e.bias_v_mps) << "  # [m/s] W\n";
  os << indent << "  noise_p: " << vec(e.noise_p_m) << "  # [m] W, std dev per tick\n";
  os << indent << "  noise_v: " << vec(e.noise_v_mps) << "  # [m/s] W, std dev per tick\n";
  os << indent << "  flow_coupling: " << (e.flow_coupling ? "true" : "false") << "\n";
  os << indent << "  min_height: " << format_number(e.min_height_m) << "  # [m]\n";
}

bool any_on(const AgentModel& a) { return !(a == AgentModel{}); }
}  // namespace

AgentsSpec parse_agents(YamlMap agents, const std::vector<DroneSpec>& drones) {
  AgentsSpec spec;
  if (agents.has("default")) {
    YamlMap m = agents.map("default");
    spec.default_agent = parse_model(m, AgentModel{});
    m.finish();
  }
  if (agents.has("overrides")) {
    const YAML::Node list = agents.node("overrides");
    if (!list.IsSequence()) agents.fail_at(list, "overrides", "expected a list of {id, ...}");
    std::map<DroneId, int> line_of;
    for (std::size_t i = 0; i < list.size(); ++i) {
      YamlMap m(list[i], agents.file(), agents.key_path("overrides") + "[" + std::to_string(i) + "]");
      const auto id = DroneId(m.integer("id", std::nullopt, std::numeric_limits<DroneId>::min(),
                                        std::numeric_limits<DroneId>::max()));
      if (auto it = line_of.find(id); it != line_of.end())
        m.fail("id", "duplicate agent override for drone " + std::to_string(id) + " (first given at line " +
                         std::to_string(it->second) + ")");
      line_of[id] = list[i].Mark().line + 1;
      const auto d = std::find_if(drones.begin(), drones.end(), [id](const DroneSpec& x) { return x.id == id; });
      if (d == drones.end()) m.fail("id", "no drone with id " + std::to_string(id));
      if (!is_flying(*d)) m.fail("id", "drone " + std::to_string(id) + " is virtual: it has no agent");
      spec.overrides[id] = parse_model(m, spec.default_agent);
      m.finish();
    }
  }
  agents.finish();
  return spec;
}

void write_agents(std::ostream& os, const AgentsSpec& spec) {
  if (spec == AgentsSpec{}) return;
  os << "agents:\n  default:\n";
  write_model(os, spec.default_agent, "    ");
  if (spec.overrides.empty()) return;
  os << "  overrides:\n";
  for (const auto& [id, a] : spec.overrides) {
    os << "    - id: " << id << "\n";
    write_model(os, a, "      ");
  }
}

Path parse_path(YamlMap m) {
  Path p;
  if (m.has("waypoints") == m.has("circle")) m.fail("waypoints", "give exactly one of waypoints or circle");
  if (m.has("circle")) {
    YamlMap c = m.map("circle");
    p.kind = Path::Kind::circle;
    p.circle.centre = c.vec3("centre", Vec3::Zero());
    p.circle.radius_m = c.number("radius", std::nullopt, 0.0, kInf);
    p.circle.rate_rad_s = c.number("rate");
    p.circle.phase_rad = c.number("phase", 0.0);
    c.finish();
  } else {
    const YAML::Node list = m.node("waypoints");
    if (!list.IsSequence() || list.size() == 0) m.fail_at(list, "waypoints", "expected a non-empty list of {t, p}");
    p.kind = Path::Kind::waypoints;
    for (std::size_t i = 0; i < list.size(); ++i) {
      YamlMap w(list[i], m.file(), m.key_path("waypoints") + "[" + std::to_string(i) + "]");
      Waypoint x;
      x.t_s = w.number("t", std::nullopt, p.waypoints.empty() ? 0.0 : p.waypoints.back().t_s, kInf);
      if (!p.waypoints.empty() && !(x.t_s > p.waypoints.back().t_s))
        w.fail("t", "waypoint times must increase strictly, got " + format_number(x.t_s) + " after " +
                        format_number(p.waypoints.back().t_s));
      x.p = w.vec3("p");
      w.finish();
      p.waypoints.push_back(x);
    }
  }
  m.finish();
  return p;
}

std::string path_yaml(const Path& p) {
  if (p.kind == Path::Kind::circle)
    return "{circle: {centre: " + vec(p.circle.centre) + ", radius: " + format_number(p.circle.radius_m) +
           ", rate: " + format_number(p.circle.rate_rad_s) + ", phase: " + format_number(p.circle.phase_rad) + "}}";
  std::string out = "{waypoints: [";
  for (std::size_t i = 0; i < p.waypoints.size(); ++i)
    out += std::string(i ? ", " : "") + "{t: " + format_number(p.waypoints[i].t_s) + ", p: " + vec(p.waypoints[i].p) + "}";
  return out + "]}";
}

namespace detail {

void check_path(const Path& p, const std::string& k, const ValidationFailure& fail) {
  if (p.kind == Path::Kind::circle) {
    if (!p.circle.centre.allFinite()) fail(k + ".circle.centre", "must be finite, got " + vec(p.circle.centre), "");
    if (!(std::isfinite(p.circle.radius_m) && p.circle.radius_m >= 0.0))
      fail(k + ".circle.radius", "must be finite and >= 0 m, got " + format_number(p.circle.radius_m), "");
    if (!std::isfinite(p.circle.rate_rad_s)) fail(k + ".circle.rate", "must be finite", "");
    if (!std::isfinite(p.circle.phase_rad)) fail(k + ".circle.phase", "must be finite", "");
  } else if (p.kind == Path::Kind::waypoints) {
    if (p.waypoints.empty()) fail(k + ".waypoints", "must list at least one waypoint", "");
    for (std::size_t i = 0; i < p.waypoints.size(); ++i) {
      const std::string w = k + ".waypoints[" + std::to_string(i) + "]";
      const double t = p.waypoints[i].t_s;
      if (!(std::isfinite(t) && t >= 0.0)) fail(w + ".t", "must be finite and >= 0 s, got " + format_number(t), "");
      if (i > 0 && !(t > p.waypoints[i - 1].t_s))
        fail(w + ".t", "waypoint times must increase strictly, got " + format_number(t) + " after " +
                           format_number(p.waypoints[i - 1].t_s), "");
      if (!p.waypoints[i].p.allFinite()) fail(w + ".p", "must be finite, got " + vec(p.waypoints[i].p), "");
    }
  }
}

void check_agents(const Scenario& s, const ValidationFailure& fail) {
  auto check_model = [&](const AgentModel& a, const std::string& k) {
    if (!(std::isfinite(a.start.init_s) && a.start.init_s >= 0.0))
      fail(k + ".start.init", "must be finite and >= 0 s, got " + format_number(a.start.init_s), "");
    if (!(std::abs(a.start.clock_offset_s) <= kMaxClockOffset_s))
      fail(k + ".start.clock_offset", "must be finite and within +-3600 s, got " + format_number(a.start.clock_offset_s), "");
    const EstimateModel& e = a.estimate;
    if (!e.enabled) return;
    const std::pair<const char*, const Vec3*> nonneg[] = {
        {"lag", &e.lag_s}, {"noise_p", &e.noise_p_m}, {"noise_v", &e.noise_v_mps}};
    for (const auto& [name, v] : nonneg)
      if (!(v->allFinite() && v->minCoeff() >= 0.0))
        fail(k + ".estimate." + name, std::string("components must be finite and >= 0, got ") + vec(*v), "");
    if (!e.bias_p_m.allFinite()) fail(k + ".estimate.bias_p", "must be finite, got " + vec(e.bias_p_m), "");
    if (!e.bias_v_mps.allFinite()) fail(k + ".estimate.bias_v", "must be finite, got " + vec(e.bias_v_mps), "");
    if (!(std::isfinite(e.min_height_m) && e.min_height_m > 0.0))
      fail(k + ".estimate.min_height", "must be finite and > 0 m, got " + format_number(e.min_height_m), "");
  };
  check_model(s.agents.default_agent, "agents.default");
  std::size_t i = 0;
  for (const auto& [id, a] : s.agents.overrides) {
    const std::string k = "agents.overrides[" + std::to_string(i++) + "]";
    check_model(a, k);
    std::size_t j = 0;
    while (j < s.drones.size() && s.drones[j].id != id) ++j;
    if (j == s.drones.size()) fail(k + ".id", "no drone with id " + std::to_string(id), "");
    if (!is_flying(s.drones[j]))
      fail(k + ".id", "drone " + std::to_string(id) + " is virtual: it has no agent",
           "drones[" + std::to_string(j) + "].kind");
  }
  bool any = any_on(s.agents.default_agent);
  for (std::size_t j = 0; j < s.drones.size(); ++j) {
    const DroneSpec& d = s.drones[j];
    if (!is_flying(d)) continue;
    const AgentModel& a = s.agents.for_drone(d.id);
    any = any || any_on(a);
    const std::string where = s.agents.overrides.count(d.id) ? "agents.overrides" : "agents.default";
    // Before its start, or while gated, its motors are off: it must be resting on the ground.
    if ((a.start.init_s > 0.0 || a.start.gate) &&
        !(d.initial.rho_W.z() == 0.0 && d.initial.v_W.isZero(0.0) && d.initial.w_B.isZero(0.0)))
      fail("drones[" + std::to_string(j) + "].start.position",
           "must rest on the ground (z = 0, at rest) when its agent starts late or is gated: its motors are off "
           "until then",
           where + ".start");
    if (a.compensation != Compensation::none)
      for (std::size_t m = 0; m < s.drones.size(); ++m) {
        if (m == j || !is_flying(s.drones[m])) continue;
        if (s.links.for_link(s.drones[m].id, d.id).stale == netem::StalePolicy::predict)
          fail(where + ".compensation",
               "drone " + std::to_string(d.id) + " compensates the delay, and its link from " +
                   std::to_string(s.drones[m].id) +
                   " has stale: predict, which extrapolates stale reads already (use stale: hold with a compensation)",
               "links");
      }
  }
  if (any && s.feedforward == Feedforward::full)
    fail("feedforward", "full (the inproc oracle of true states) cannot run with an `agents:` model: use agent",
         "agents");
  check_path(s.formation.centre, "formation.path", fail);
  bool paths = s.formation.centre.active();
  for (std::size_t j = 0; j < s.drones.size(); ++j) {
    check_path(s.drones[j].path, "drones[" + std::to_string(j) + "].path", fail);
    paths = paths || s.drones[j].path.active();
  }
  if (paths && s.feedforward == Feedforward::full)
    fail("feedforward", "full (the inproc oracle) assumes constant references: use agent with a `path:`", "");
}

}  // namespace detail

}  // namespace swarmsim
