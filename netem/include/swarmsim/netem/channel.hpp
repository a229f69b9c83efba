#pragma once
// The link's condition over time, independent of the samples: the Gilbert-Elliott chain (one
// state per tick) and the outage schedule (scheduled plus random dropouts). Both are generated
// lazily from their own seeded stream, so they are pure functions of (config, seed).
// Times are integer nanoseconds of simulated time.
#include <cstdint>
#include <deque>
#include <optional>
#include <utility>
#include <vector>

#include "swarmsim/netem/link_config.hpp"
#include "swarmsim/netem/rng.hpp"

namespace swarmsim::netem {

using Nanos = std::int64_t;
Nanos to_nanos(double t_s);       // round to the nearest nanosecond
double to_seconds(Nanos t_ns);

class GilbertElliott {
 public:
  GilbertElliott(const BurstConfig& cfg, std::uint64_t seed);
  bool bad(std::int64_t tick);               // state at tick (ticks < 0 read tick 0)
  double loss_probability(std::int64_t tick);
  void forget_before(std::int64_t tick);     // ticks below will not be asked again

 private:
  BurstConfig cfg_;
  Rng rng_;
  std::int64_t base_ = 0;        // tick of states_.front()
  std::deque<bool> states_;      // true = bad
};

class OutageSchedule {
 public:
  OutageSchedule(const std::vector<Dropout>& scheduled, const RandomDropoutConfig& random,
                 std::uint64_t seed);
  // If t lies in an outage: the time the link is back (the end of the chain of overlapping
  // outages covering t). nullopt if the link is up at t.
  std::optional<Nanos> outage_end(Nanos t);
  void forget_before(Nanos t);  // times below will not be asked again

 private:
  void generate_until(Nanos t);
  std::optional<Nanos> covering_end(Nanos t);
  std::vector<std::pair<Nanos, Nanos>> scheduled_;  // [start, end), sorted by start
  RandomDropoutConfig random_;
  Rng rng_;
  double next_start_s_ = 0.0;
  std::deque<std::pair<Nanos, Nanos>> random_events_;  // [start, end), sorted by start
};

}  // namespace swarmsim::netem
