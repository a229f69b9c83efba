#include "swarmsim/netem/channel.hpp"

#include <algorithm>
#include <cmath>

namespace swarmsim::netem {

Nanos to_nanos(double t_s) { return std::llround(t_s * 1e9); }
double to_seconds(Nanos t_ns) { return double(t_ns) / 1e9; }

GilbertElliott::GilbertElliott(const BurstConfig& cfg, std::uint64_t seed) : cfg_(cfg), rng_(seed) {
  // Stationary start: P(bad) = p_gb / (p_gb + p_bg).
  const double sum = cfg_.p_good_to_bad + cfg_.p_bad_to_good;
  const double pi_bad = sum > 0.0 ? cfg_.p_good_to_bad / sum : 0.0;
  states_.push_back(rng_.uniform() < pi_bad);
}

bool GilbertElliott::bad(std::int64_t tick) {
  tick = std::max(tick, base_);
  while (base_ + std::int64_t(states_.size()) <= tick) {
    const bool was_bad = states_.back();
    const double u = rng_.uniform();
    states_.push_back(was_bad ? !(u < cfg_.p_bad_to_good) : u < cfg_.p_good_to_bad);
  }
  return states_[std::size_t(tick - base_)];
}

double GilbertElliott::loss_probability(std::int64_t tick) {
  return bad(tick) ? cfg_.loss_in_bad : cfg_.loss_in_good;
}

void GilbertElliott::forget_before(std::int64_t tick) {
  bad(tick);  // make sure the state at `tick` exists before dropping its predecessors
  while (base_ < tick && states_.size() > 1) {
    states_.pop_front();
    ++base_;
  }
}

OutageSchedule::OutageSchedule(const std::vector<Dropout>& scheduled,
                               const RandomDropoutConfig& random, std::uint64_t seed)
    : random_(random), rng_(seed) {
  for (const auto& d : scheduled)
    scheduled_.emplace_back(to_nanos(d.at_s), to_nanos(d.at_s + d.duration_s));
  std::sort(scheduled_.begin(), scheduled_.end());
  if (random_.rate_hz > 0.0) next_start_s_ = rng_.exponential(1.0 / random_.rate_hz);
}

void OutageSchedule::generate_until(Nanos t) {
  if (random_.rate_hz <= 0.0) return;
  while (to_nanos(next_start_s_) <= t) {
    const double duration = rng_.exponential(random_.mean_duration_s);
    random_events_.emplace_back(to_nanos(next_start_s_), to_nanos(next_start_s_ + duration));
    next_start_s_ += rng_.exponential(1.0 / random_.rate_hz);
  }
}

std::optional<Nanos> OutageSchedule::covering_end(Nanos t) {
  generate_until(t);
  std::optional<Nanos> end;
  for (const auto& [s, e] : scheduled_) {
    if (s > t) break;
    if (t < e) end = std::max(end.value_or(e), e);
  }
  for (const auto& [s, e] : random_events_) {
    if (s > t) break;
    if (t < e) end = std::max(end.value_or(e), e);
  }
  return end;
}

std::optional<Nanos> OutageSchedule::outage_end(Nanos t) {
  std::optional<Nanos> end = covering_end(t);
  if (!end) return std::nullopt;
  while (auto later = covering_end(*end)) end = later;  // an outage starting as this one ends
  return end;
}

void OutageSchedule::forget_before(Nanos t) {
  while (!scheduled_.empty() && scheduled_.front().second <= t) scheduled_.erase(scheduled_.begin());
  while (!random_events_.empty() && random_events_.front().second <= t) random_events_.pop_front();
}

}  // namespace swarmsim::netem
