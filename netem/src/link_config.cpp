#include "swarmsim/netem/link_config.hpp"

#include <cmath>
#include <functional>
#include <sstream>
#include <stdexcept>

namespace swarmsim::netem {

namespace {
std::string num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

std::optional<ConfigError> non_negative(const std::string& key, double v) {
  if (!std::isfinite(v)) return ConfigError{key, "must be finite"};
  if (v < 0.0) return ConfigError{key, "must be >= 0, got " + num(v)};
  return std::nullopt;
}

std::optional<ConfigError> probability(const std::string& key, double v) {
  if (!std::isfinite(v) || v < 0.0 || v > 1.0)
    return ConfigError{key, "must be a probability in [0, 1], got " + num(v)};
  return std::nullopt;
}

std::optional<ConfigError> finite(const std::string& key, double v) {
  if (!std::isfinite(v)) return ConfigError{key, "must be finite"};
  return std::nullopt;
}

// Parameters of a distribution other than the chosen one must stay 0 (a sweep or an override
// that sets them would otherwise be silently ignored).
std::optional<ConfigError> check_jitter(const JitterConfig& j, double delay_s) {
  struct Param {
    const char* key;
    double value;
    JitterDist owner;
  };
  const Param params[] = {{"jitter.a", j.a_s, JitterDist::uniform},
                          {"jitter.b", j.b_s, JitterDist::uniform},
                          {"jitter.sigma", j.sigma_s, JitterDist::normal},
                          {"jitter.mu_log", j.mu_log, JitterDist::lognormal},
                          {"jitter.sigma_log", j.sigma_log, JitterDist::lognormal},
                          {"jitter.scale", j.scale_s, JitterDist::pareto},
                          {"jitter.shape", j.shape, JitterDist::pareto}};
  for (const auto& p : params) {
    if (auto e = finite(p.key, p.value)) return e;
    if (p.owner != j.dist && p.value != 0.0)
      return ConfigError{p.key, "is set but jitter.dist is " + std::string(to_string(j.dist))};
  }
  switch (j.dist) {
    case JitterDist::none:
      break;
    case JitterDist::uniform:
      if (j.b_s < j.a_s) return ConfigError{"jitter.b", "must be >= jitter.a"};
      if (delay_s + j.a_s < 0.0) return ConfigError{"jitter.a", "delay + a must be >= 0"};
      break;
    case JitterDist::normal:
      return non_negative("jitter.sigma", j.sigma_s);
    case JitterDist::lognormal:
      return non_negative("jitter.sigma_log", j.sigma_log);
    case JitterDist::pareto:
      if (!(j.scale_s > 0.0)) return ConfigError{"jitter.scale", "must be > 0"};
      if (!(j.shape > 0.0)) return ConfigError{"jitter.shape", "must be > 0"};
      break;
  }
  return std::nullopt;
}

// Sweep keys: name -> field.
const std::vector<std::pair<std::string, std::function<double&(LinkConfig&)>>>& fields() {
  static const std::vector<std::pair<std::string, std::function<double&(LinkConfig&)>>> f = {
      {"delay", [](LinkConfig& c) -> double& { return c.delay_s; }},
      {"jitter.a", [](LinkConfig& c) -> double& { return c.jitter.a_s; }},
      {"jitter.b", [](LinkConfig& c) -> double& { return c.jitter.b_s; }},
      {"jitter.sigma", [](LinkConfig& c) -> double& { return c.jitter.sigma_s; }},
      {"jitter.mu_log", [](LinkConfig& c) -> double& { return c.jitter.mu_log; }},
      {"jitter.sigma_log", [](LinkConfig& c) -> double& { return c.jitter.sigma_log; }},
      {"jitter.scale", [](LinkConfig& c) -> double& { return c.jitter.scale_s; }},
      {"jitter.shape", [](LinkConfig& c) -> double& { return c.jitter.shape; }},
      {"drift", [](LinkConfig& c) -> double& { return c.drift; }},
      {"loss", [](LinkConfig& c) -> double& { return c.loss; }},
      {"burst.p_good_to_bad", [](LinkConfig& c) -> double& { return c.burst.p_good_to_bad; }},
      {"burst.p_bad_to_good", [](LinkConfig& c) -> double& { return c.burst.p_bad_to_good; }},
      {"burst.loss_in_good", [](LinkConfig& c) -> double& { return c.burst.loss_in_good; }},
      {"burst.loss_in_bad", [](LinkConfig& c) -> double& { return c.burst.loss_in_bad; }},
      {"startup.duration", [](LinkConfig& c) -> double& { return c.startup.duration_s; }},
      {"startup.loss", [](LinkConfig& c) -> double& { return c.startup.loss; }},
      {"random_dropouts.rate", [](LinkConfig& c) -> double& { return c.random_dropouts.rate_hz; }},
      {"random_dropouts.mean_duration",
       [](LinkConfig& c) -> double& { return c.random_dropouts.mean_duration_s; }},
      {"service_rate", [](LinkConfig& c) -> double& { return c.service_rate_hz; }},
      {"backlog", [](LinkConfig& c) -> double& { return c.backlog_s; }},
      {"rto", [](LinkConfig& c) -> double& { return c.rto_s; }},
      {"quantisation.p_lsb", [](LinkConfig& c) -> double& { return c.quant.p_lsb_m; }},
      {"quantisation.v_lsb", [](LinkConfig& c) -> double& { return c.quant.v_lsb_mps; }},
      {"range", [](LinkConfig& c) -> double& { return c.range_m; }},
      {"send_every", [](LinkConfig& c) -> double& { return c.send_every; }},
  };
  return f;
}
}  // namespace

std::optional<ConfigError> check(const LinkConfig& c) {
  if (auto e = non_negative("delay", c.delay_s)) return e;
  if (auto e = check_jitter(c.jitter, c.delay_s)) return e;
  if (auto e = non_negative("drift", c.drift)) return e;
  if (auto e = probability("loss", c.loss)) return e;
  if (auto e = probability("burst.p_good_to_bad", c.burst.p_good_to_bad)) return e;
  if (auto e = probability("burst.p_bad_to_good", c.burst.p_bad_to_good)) return e;
  if (auto e = probability("burst.loss_in_good", c.burst.loss_in_good)) return e;
  if (auto e = probability("burst.loss_in_bad", c.burst.loss_in_bad)) return e;
  if (c.burst.p_good_to_bad > 0.0 && c.burst.p_bad_to_good == 0.0)
    return ConfigError{"burst.p_bad_to_good",
                       "must be > 0 when p_good_to_bad > 0 (else the link is bad forever: use loss)"};
  if (auto e = non_negative("startup.duration", c.startup.duration_s)) return e;
  if (auto e = probability("startup.loss", c.startup.loss)) return e;
  for (std::size_t i = 0; i < c.dropouts.size(); ++i) {
    const std::string k = "dropouts[" + std::to_string(i) + "]";
    if (auto e = non_negative(k + ".at", c.dropouts[i].at_s)) return e;
    if (auto e = finite(k + ".duration", c.dropouts[i].duration_s)) return e;
    if (!(c.dropouts[i].duration_s > 0.0)) return ConfigError{k + ".duration", "must be > 0"};
  }
  if (auto e = non_negative("random_dropouts.rate", c.random_dropouts.rate_hz)) return e;
  if (auto e = non_negative("random_dropouts.mean_duration", c.random_dropouts.mean_duration_s))
    return e;
  if (c.random_dropouts.rate_hz > 0.0 && c.random_dropouts.mean_duration_s == 0.0)
    return ConfigError{"random_dropouts.mean_duration", "must be > 0 when rate > 0"};
  if (auto e = non_negative("service_rate", c.service_rate_hz)) return e;
  if (auto e = non_negative("backlog", c.backlog_s)) return e;
  if (auto e = non_negative("rto", c.rto_s)) return e;
  if (auto e = non_negative("quantisation.p_lsb", c.quant.p_lsb_m)) return e;
  if (auto e = non_negative("quantisation.v_lsb", c.quant.v_lsb_mps)) return e;
  if (auto e = non_negative("range", c.range_m)) return e;
  if (!(c.send_every >= 1.0 && c.send_every <= 1e6 && c.send_every == std::floor(c.send_every)))
    return ConfigError{"send_every", "must be a whole number of ticks in 1..1000000"};
  if (c.mode == Mode::best_effort) {
    if (c.backlog_s > 0.0) return ConfigError{"backlog", "needs mode reliable_fifo"};
    if (c.service_rate_hz > 0.0) return ConfigError{"service_rate", "needs mode reliable_fifo"};
  } else {
    // Every lost transmission is repeated: each must have a chance to get through.
    if (!(c.rto_s > 0.0)) return ConfigError{"rto", "must be > 0 in mode reliable_fifo"};
    // (The start-up window is finite and a bad burst state is left with p_bad_to_good > 0.)
    if (c.loss >= 1.0) return ConfigError{"loss", "must be < 1 in mode reliable_fifo"};
    if (c.burst.loss_in_good >= 1.0 && (c.burst.p_good_to_bad == 0.0 || c.burst.loss_in_bad >= 1.0))
      return ConfigError{"burst.loss_in_good",
                         "must be < 1 in mode reliable_fifo unless the bad state loses less"};
    if (c.backlog_s > 0.0 && c.service_rate_hz == 0.0)
      return ConfigError{"service_rate", "must be > 0 with a backlog (delay = backlog / rate)"};
  }
  return std::nullopt;
}

void validate(const LinkConfig& cfg) {
  if (auto e = check(cfg)) throw std::invalid_argument(e->key + ": " + e->reason);
}

bool set_field(LinkConfig& cfg, std::string_view key, double value) {
  for (const auto& [name, field] : fields()) {
    if (name == key) {
      field(cfg) = value;
      return true;
    }
  }
  return false;
}

const std::vector<std::string>& sweep_keys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> k;
    for (const auto& f : fields()) k.push_back(f.first);
    return k;
  }();
  return keys;
}

std::string_view to_string(Mode m) {
  return m == Mode::best_effort ? "best_effort" : "reliable_fifo";
}
std::string_view to_string(JitterDist d) {
  switch (d) {
    case JitterDist::none: return "none";
    case JitterDist::uniform: return "uniform";
    case JitterDist::normal: return "normal";
    case JitterDist::lognormal: return "lognormal";
    case JitterDist::pareto: return "pareto";
  }
  return "none";
}
std::string_view to_string(StalePolicy s) {
  switch (s) {
    case StalePolicy::zero: return "zero";
    case StalePolicy::hold: return "hold";
    case StalePolicy::predict: return "predict";
  }
  return "zero";
}
std::string_view to_string(Initial i) { return i == Initial::preroll ? "preroll" : "none"; }

std::optional<Mode> parse_mode(std::string_view s) {
  for (Mode m : {Mode::best_effort, Mode::reliable_fifo})
    if (to_string(m) == s) return m;
  return std::nullopt;
}
std::optional<JitterDist> parse_jitter_dist(std::string_view s) {
  for (JitterDist d : {JitterDist::none, JitterDist::uniform, JitterDist::normal,
                       JitterDist::lognormal, JitterDist::pareto})
    if (to_string(d) == s) return d;
  return std::nullopt;
}
std::optional<StalePolicy> parse_stale(std::string_view s) {
  for (StalePolicy p : {StalePolicy::zero, StalePolicy::hold, StalePolicy::predict})
    if (to_string(p) == s) return p;
  return std::nullopt;
}
std::optional<Initial> parse_initial(std::string_view s) {
  for (Initial i : {Initial::preroll, Initial::none})
    if (to_string(i) == s) return i;
  return std::nullopt;
}

}  // namespace swarmsim::netem
