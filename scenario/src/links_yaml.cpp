#include "swarmsim/scenario/links_yaml.hpp"

#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>

#include "swarmsim/netem/presets.hpp"

namespace swarmsim {

namespace {
using netem::LinkConfig;
constexpr double kInf = std::numeric_limits<double>::infinity();

// The names a scenario file may use for each enum.
template <typename E>
std::vector<std::string> names_of(std::initializer_list<E> values) {
  std::vector<std::string> out;
  for (E v : values) out.emplace_back(netem::to_string(v));
  return out;
}
const std::vector<std::string> kModes = names_of({netem::Mode::best_effort, netem::Mode::reliable_fifo});
const std::vector<std::string> kDists =
    names_of({netem::JitterDist::none, netem::JitterDist::uniform, netem::JitterDist::normal,
              netem::JitterDist::lognormal, netem::JitterDist::pareto});
const std::vector<std::string> kStales =
    names_of({netem::StalePolicy::zero, netem::StalePolicy::hold, netem::StalePolicy::predict});
const std::vector<std::string> kInitials = names_of({netem::Initial::preroll, netem::Initial::none});

// A nested section given as a map, or as the scalar `none` (all zero).
std::optional<YamlMap> section_or_none(YamlMap& m, const std::string& key) {
  const YAML::Node n = m.node(key);
  if (n.IsScalar() && n.Scalar() == "none") return std::nullopt;
  if (!n.IsMap()) m.fail_at(n, key, "expected a map or 'none'");
  return YamlMap(n, m.file(), m.key_path(key));
}

netem::JitterConfig parse_jitter(YamlMap& m, double delay_s) {
  netem::JitterConfig j;
  auto s = section_or_none(m, "jitter");
  if (!s) return j;
  j.dist = *netem::parse_jitter_dist(s->choice("dist", kDists));
  switch (j.dist) {
    case netem::JitterDist::none:
      break;
    case netem::JitterDist::uniform:
      j.a_s = s->number("a", std::nullopt, -delay_s, kInf);
      j.b_s = s->number("b", std::nullopt, j.a_s, kInf);
      break;
    case netem::JitterDist::normal:
      j.sigma_s = s->number("sigma", std::nullopt, 0.0, kInf);
      break;
    case netem::JitterDist::lognormal:
      j.mu_log = s->number("mu_log");
      j.sigma_log = s->number("sigma_log", std::nullopt, 0.0, kInf);
      break;
    case netem::JitterDist::pareto:
      j.scale_s = s->number("scale", std::nullopt, 1e-12, kInf);
      j.shape = s->number("shape", std::nullopt, 1e-12, kInf);
      break;
  }
  s->finish();
  return j;
}

std::vector<netem::Dropout> parse_dropouts(YamlMap& m) {
  const YAML::Node n = m.node("dropouts");
  if (!n.IsSequence()) m.fail_at(n, "dropouts", "expected a list of {at, duration}");
  std::vector<netem::Dropout> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    YamlMap d(n[i], m.file(), m.key_path("dropouts") + "[" + std::to_string(i) + "]");
    netem::Dropout x;
    x.at_s = d.number("at", std::nullopt, 0.0, kInf);
    x.duration_s = d.number("duration", std::nullopt, 1e-12, kInf);
    d.finish();
    out.push_back(x);
  }
  return out;
}

// The node a config key ("jitter.sigma", "dropouts[1].at") was read from, if it was given.
std::optional<YAML::Node> node_of(const YAML::Node& map, const std::string& key) {
  YAML::Node n = map;
  std::size_t pos = 0;
  while (pos < key.size()) {
    const std::size_t end = key.find_first_of(".[", pos);
    const std::string part = key.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
    if (!n.IsMap() || !n[part]) return std::nullopt;
    n = n[part];
    pos = end == std::string::npos ? key.size() : end;
    if (pos < key.size() && key[pos] == '[') {
      const std::size_t close = key.find(']', pos);
      const std::size_t idx = std::stoul(key.substr(pos + 1, close - pos - 1));
      if (!n.IsSequence() || idx >= n.size()) return std::nullopt;
      n = n[idx];
      pos = close + 1;
    }
    if (pos < key.size() && key[pos] == '.') ++pos;
  }
  return n;
}

struct SectionDefaults {
  std::optional<netem::StalePolicy> stale;
  std::optional<netem::Initial> initial;
};

// A link given as a map: {preset: NAME, <field overrides>}; fields absent keep `base`'s values
// (or the preset's, if one is named). The section's stale/initial apply unless set here.
// Without `preset:`, a map that sets any field is a link of its own: preset "custom" (links.json says so).
LinkConfig parse_link_map(YamlMap& m, const LinkConfig& base, const SectionDefaults& section) {
  LinkConfig c = m.has("preset") ? netem::preset(m.choice("preset", netem::preset_names())) : base;
  if (!m.has("preset"))
    for (const auto& kv : m.self())
      if (const std::string k = kv.first.Scalar(); k != "from" && k != "to") c.preset = "custom";
  if (m.has("mode"))
    c.mode = *netem::parse_mode(m.choice("mode", kModes));
  c.delay_s = m.number("delay", c.delay_s, 0.0, kInf);
  if (m.has("jitter")) c.jitter = parse_jitter(m, c.delay_s);
  c.drift = m.number("drift", c.drift, 0.0, kInf);
  c.loss = m.number("loss", c.loss, 0.0, 1.0);
  if (m.has("burst")) {
    c.burst = {};
    if (auto s = section_or_none(m, "burst")) {
      c.burst.p_good_to_bad = s->number("p_good_to_bad", std::nullopt, 0.0, 1.0);
      c.burst.p_bad_to_good = s->number("p_bad_to_good", std::nullopt, 0.0, 1.0);
      c.burst.loss_in_good = s->number("loss_in_good", 0.0, 0.0, 1.0);
      c.burst.loss_in_bad = s->number("loss_in_bad", 1.0, 0.0, 1.0);
      s->finish();
    }
  }
  if (m.has("startup")) {
    c.startup = {};
    if (auto s = section_or_none(m, "startup")) {
      c.startup.duration_s = s->number("duration", std::nullopt, 0.0, kInf);
      c.startup.loss = s->number("loss", std::nullopt, 0.0, 1.0);
      s->finish();
    }
  }
  if (m.has("dropouts")) c.dropouts = parse_dropouts(m);
  if (m.has("random_dropouts")) {
    c.random_dropouts = {};
    if (auto s = section_or_none(m, "random_dropouts")) {
      c.random_dropouts.rate_hz = s->number("rate", std::nullopt, 0.0, kInf);
      c.random_dropouts.mean_duration_s = s->number("mean_duration", std::nullopt, 0.0, kInf);
      s->finish();
    }
  }
  c.service_rate_hz = m.number("service_rate", c.service_rate_hz, 0.0, kInf);
  c.backlog_s = m.number("backlog", c.backlog_s, 0.0, kInf);
  c.rto_s = m.number("rto", c.rto_s, 0.0, kInf);
  if (m.has("quantisation")) {
    c.quant = {};
    if (auto s = section_or_none(m, "quantisation")) {
      c.quant.p_lsb_m = s->number("p_lsb", std::nullopt, 0.0, kInf);
      c.quant.v_lsb_mps = s->number("v_lsb", std::nullopt, 0.0, kInf);
      s->finish();
    }
  }
  c.range_m = m.number("range", c.range_m, 0.0, kInf);
  c.send_every = m.number("send_every", c.send_every, 1.0, 1e6);
  if (m.has("stale")) c.stale = *netem::parse_stale(m.choice("stale", kStales));
  else if (section.stale) c.stale = *section.stale;
  if (m.has("initial")) c.initial = *netem::parse_initial(m.choice("initial", kInitials));
  else if (section.initial) c.initial = *section.initial;
  m.finish();

  // Cross-field errors: at the field if it was given here, else at the map (preset's value).
  if (auto e = netem::check(c)) {
    if (auto n = node_of(m.self(), e->key)) m.fail_at(*n, e->key, e->reason);
    m.fail_at(m.self(), e->key, e->reason + " (value of preset '" + c.preset + "')");
  }
  return c;
}

LinkConfig parse_default(YamlMap& links, const SectionDefaults& section) {
  if (links.has("default") && links.node("default").IsMap()) {
    YamlMap m(links.node("default"), links.file(), links.key_path("default"));
    LinkConfig custom;  // a plain map: every field from LinkConfig's defaults
    custom.preset = "custom";
    return parse_link_map(m, custom, section);
  }
  // A bare preset name (default: ideal).
  LinkConfig c = netem::preset(links.choice("default", netem::preset_names(), std::string("ideal")));
  if (section.stale) c.stale = *section.stale;
  if (section.initial) c.initial = *section.initial;
  return c;
}
}  // namespace

netem::LinksSpec parse_links(YamlMap links) {
  SectionDefaults section;
  if (links.has("stale")) section.stale = netem::parse_stale(links.choice("stale", kStales));
  if (links.has("initial")) section.initial = netem::parse_initial(links.choice("initial", kInitials));

  netem::LinksSpec spec;
  spec.default_link = parse_default(links, section);

  if (links.has("overrides")) {
    const YAML::Node list = links.node("overrides");
    if (!list.IsSequence()) links.fail_at(list, "overrides", "expected a list of {from, to, ...}");
    std::map<std::pair<DroneId, DroneId>, int> line_of;
    constexpr std::int64_t lo = std::numeric_limits<DroneId>::min();
    constexpr std::int64_t hi = std::numeric_limits<DroneId>::max();
    for (std::size_t i = 0; i < list.size(); ++i) {
      YamlMap m(list[i], links.file(), links.key_path("overrides") + "[" + std::to_string(i) + "]");
      const auto from = DroneId(m.integer("from", std::nullopt, lo, hi));
      const auto to = DroneId(m.integer("to", std::nullopt, lo, hi));
      if (from == to) m.fail("to", "a link joins two different drones, got from = to = " + std::to_string(to));
      const auto pair = std::make_pair(from, to);
      if (auto it = line_of.find(pair); it != line_of.end())
        m.fail("from", "duplicate link " + std::to_string(from) + " -> " + std::to_string(to) +
                           " (first given at line " + std::to_string(it->second) + ")");
      line_of[pair] = list[i].Mark().line + 1;
      spec.overrides[pair] = parse_link_map(m, spec.default_link, section);
    }
  }
  links.finish();
  return spec;
}

}  // namespace swarmsim
