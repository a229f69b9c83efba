#pragma once
// Configuration of one directed link i -> j (pure data). Times in seconds, rates in 1/s,
// probabilities in [0, 1]. The model is described in docs/NETEM.md; the presets in presets.hpp.
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "swarmsim/core/types.hpp"

namespace swarmsim::netem {

// best_effort: every sample delayed and lost on its own (UDP-like, reorders when jitter > tick).
// reliable_fifo: in-order, never lost, a loss costs a retransmission timeout (TCP-like).
enum class Mode { best_effort, reliable_fifo };

// Distribution of the random part of the delay, added to LinkConfig::delay_s.
enum class JitterDist { none, uniform, normal, lognormal, pareto };

// What the receiver uses at a tick when no sample newer than the last one read was delivered.
enum class StalePolicy { zero, hold, predict };

// What the receiver holds before the first sample sent at t >= 0 arrives.
enum class Initial { preroll, none };

struct JitterConfig {
  JitterDist dist = JitterDist::none;
  double a_s = 0.0, b_s = 0.0;               // uniform on [a, b]
  double sigma_s = 0.0;                      // normal N(0, sigma^2), truncated so delay >= 0
  double mu_log = 0.0, sigma_log = 0.0;      // lognormal: ln(jitter / 1 s) ~ N(mu, sigma^2)
  double scale_s = 0.0, shape = 0.0;         // pareto: P(jitter > x) = (scale / x)^shape, x >= scale
  bool operator==(const JitterConfig&) const = default;
};

// Gilbert-Elliott two-state loss chain, one transition per tick; stationary at t = 0.
// p_good_to_bad = 0 keeps the chain in `good` (then only loss_in_good acts).
struct BurstConfig {
  double p_good_to_bad = 0.0;  // per tick
  double p_bad_to_good = 0.0;  // per tick
  double loss_in_good = 0.0;
  double loss_in_bad = 0.0;
  bool operator==(const BurstConfig&) const = default;
};

// Loss probability `loss` on every transmission sent in [0, duration_s) (the link just set up).
struct StartupConfig {
  double duration_s = 0.0;
  double loss = 0.0;
  bool operator==(const StartupConfig&) const = default;
};

// The link is down on [at_s, at_s + duration_s).
struct Dropout {
  double at_s = 0.0;
  double duration_s = 0.0;
  bool operator==(const Dropout&) const = default;
};

// Poisson dropout starts (rate_hz) with exponential durations (mean_duration_s), from t = 0.
struct RandomDropoutConfig {
  double rate_hz = 0.0;
  double mean_duration_s = 0.0;
  bool operator==(const RandomDropoutConfig&) const = default;
};

// int16 transmission of p_e [m] and v_e [m/s]: round(x / lsb) saturated at +-32767; 0 = off.
struct QuantConfig {
  double p_lsb_m = 0.0;
  double v_lsb_mps = 0.0;
  bool operator==(const QuantConfig&) const = default;
};

struct LinkConfig {
  std::string preset = "ideal";  // name it was built from (for results)
  Mode mode = Mode::best_effort;
  double delay_s = 0.0;          // constant part of the delay
  JitterConfig jitter;
  double drift = 0.0;            // delay grows by drift * t_send (stretching, dimensionless)
  double loss = 0.0;             // i.i.d. per transmission
  BurstConfig burst;
  StartupConfig startup;
  std::vector<Dropout> dropouts;
  RandomDropoutConfig random_dropouts;
  double service_rate_hz = 0.0;  // reliable_fifo: samples delivered per second, 0 = unlimited
  double backlog_s = 0.0;        // reliable_fifo: seconds of production queued before t = 0
  double rto_s = 0.2;            // reliable_fifo: retransmission timeout
  QuantConfig quant;
  StalePolicy stale = StalePolicy::hold;  // no fresh sample: the last one stays (what most stacks do); the
                                          // thesis presets say what the thesis measured (docs/NETEM.md)
  Initial initial = Initial::preroll;
  // Range- and rate-limited exchange, decided at the sender (docs/NETEM.md, "Exchange"): the sender's
  // sample of tick k is sent on this link only if k = phase (mod send_every) and the two drones' true
  // positions of tick k are at most range_m apart.
  double range_m = 0.0;     // communication range [m], W; 0 = unlimited
  double send_every = 1.0;  // a whole number of ticks >= 1 (a double so that sweeps can set it)
  bool operator==(const LinkConfig&) const = default;
};

// Scenario `links:` section: a default and overrides per directed pair (from, to).
struct LinksSpec {
  LinkConfig default_link;
  std::map<std::pair<DroneId, DroneId>, LinkConfig> overrides;
  const LinkConfig& for_link(DroneId from, DroneId to) const {
    auto it = overrides.find({from, to});
    return it == overrides.end() ? default_link : it->second;
  }
};

// First inconsistency of a config: `key` is the field's name as in the scenario file
// ("delay", "jitter.sigma", "dropouts[2].duration", ...).
struct ConfigError {
  std::string key;
  std::string reason;
};
std::optional<ConfigError> check(const LinkConfig& cfg);
// Throws std::invalid_argument("KEY: REASON") if check() finds an error.
void validate(const LinkConfig& cfg);

// Sweep keys: sets the numeric field named `key` (one of sweep_keys()); false if unknown.
// Does not validate: call validate() after the last set_field.
bool set_field(LinkConfig& cfg, std::string_view key, double value);
const std::vector<std::string>& sweep_keys();

// Names as written in scenario files; parse_* return nullopt for an unknown name.
std::string_view to_string(Mode m);
std::string_view to_string(JitterDist d);
std::string_view to_string(StalePolicy s);
std::string_view to_string(Initial i);
std::optional<Mode> parse_mode(std::string_view s);
std::optional<JitterDist> parse_jitter_dist(std::string_view s);
std::optional<StalePolicy> parse_stale(std::string_view s);
std::optional<Initial> parse_initial(std::string_view s);

}  // namespace swarmsim::netem
