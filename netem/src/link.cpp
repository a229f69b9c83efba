#include "swarmsim/netem/link.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "swarmsim/netem/delay.hpp"
#include "swarmsim/netem/quantise.hpp"

namespace swarmsim::netem {

namespace {
// Sub-streams of the link seed, one per kind of decision.
enum Stream : std::uint64_t { kDelay = 0, kLoss = 1, kBurst = 2, kDropouts = 3 };

const LinkConfig& validated(const LinkConfig& cfg, double tick_s) {
  validate(cfg);
  if (!(std::isfinite(tick_s) && tick_s > 0.0))
    throw std::invalid_argument("tick: must be a finite period > 0 s");
  return cfg;
}

std::int64_t floor_div(std::int64_t a, std::int64_t b) {
  const std::int64_t q = a / b;
  return (a % b != 0 && ((a < 0) != (b < 0))) ? q - 1 : q;
}

bool finite(const ErrorState& e) { return e.p_e_F.allFinite() && e.v_e_F.allFinite(); }

bool may_lose(const LinkConfig& c) {
  return c.loss > 0.0 || (c.startup.loss > 0.0 && c.startup.duration_s > 0.0) || c.burst.loss_in_good > 0.0 ||
         (c.burst.p_good_to_bad > 0.0 && c.burst.loss_in_bad > 0.0);
}
}  // namespace

bool deterministic(const LinkConfig& cfg) {
  return cfg.jitter.dist == JitterDist::none && !may_lose(cfg) && !(cfg.random_dropouts.rate_hz > 0.0);
}

Link::Link(const LinkConfig& cfg, std::uint64_t seed, double tick_s)
    : cfg_(validated(cfg, tick_s)),
      tick_ns_(std::max<Nanos>(1, to_nanos(tick_s))),
      delay_ns_(to_nanos(cfg.delay_s)),
      service_ns_(cfg.service_rate_hz > 0.0 ? to_nanos(1.0 / cfg.service_rate_hz) : 0),
      rto_ns_(to_nanos(cfg.rto_s)),
      startup_end_ns_(to_nanos(cfg.startup.duration_s)),
      backlog_samples_(cfg.mode == Mode::reliable_fifo ? std::llround(cfg.backlog_s / tick_s) : 0),
      may_lose_(may_lose(cfg)) {
  const bool jitter = cfg.jitter.dist != JitterDist::none;
  const bool burst = may_lose_ && cfg.burst.p_good_to_bad > 0.0;  // else the chain stays `good` for ever
  const bool outages = !cfg.dropouts.empty() || cfg.random_dropouts.rate_hz > 0.0;
  if (!(jitter || may_lose_ || burst || outages)) return;
  random_ = std::make_unique<Random>();
  if (jitter) random_->delay.emplace(stream_seed(seed, kDelay));
  if (may_lose_) random_->loss.emplace(stream_seed(seed, kLoss));
  if (burst) random_->burst.emplace(cfg.burst, stream_seed(seed, kBurst));
  if (outages) random_->outages.emplace(cfg.dropouts, cfg.random_dropouts, stream_seed(seed, kDropouts));
}

bool Link::preroll(const ErrorState& resting) {
  if (prerolled_ || last_seq_sent_ != kNoSeq || !finite(resting)) {
    ++counts_.rejected;
    return false;
  }
  prerolled_ = true;
  resting_ = quantise(resting, cfg_.quant);
  preroll_stream_ = cfg_.initial == Initial::preroll && backlog_samples_ == 0;
  // Backlog: B resting samples sent at ticks -B..-1, queued at t = 0, served oldest first.
  for (std::int64_t i = 0; i < backlog_samples_; ++i) {
    const std::int64_t seq = i - backlog_samples_;
    in_flight_.push({i * service_ns_, seq, seq * tick_ns_, resting_});
    last_fifo_deliver_ = i * service_ns_;
  }
  return true;
}

std::int64_t Link::tick_of(Nanos t) const { return floor_div(t + tick_ns_ / 2, tick_ns_); }

double Link::loss_probability(Nanos t) {
  // Independent causes: i.i.d., burst state, start-up window.
  const double p_startup = (t >= 0 && t < startup_end_ns_) ? cfg_.startup.loss : 0.0;
  const double p_burst = random_->burst ? random_->burst->loss_probability(tick_of(t)) : cfg_.burst.loss_in_good;
  return 1.0 - (1.0 - cfg_.loss) * (1.0 - p_burst) * (1.0 - p_startup);
}

std::optional<Nanos> Link::outage_end(Nanos t) {
  return random_ && random_->outages ? random_->outages->outage_end(t) : std::nullopt;
}

SendResult Link::send(const Sample& s) {
  SendResult r;
  if (!prerolled_ || s.seq < 0 || (last_seq_sent_ != kNoSeq && s.seq <= last_seq_sent_) ||
      !std::isfinite(s.t_send_s) || !finite(s.value)) {
    ++counts_.rejected;
    return r;
  }
  const Nanos t_send = to_nanos(s.t_send_s);
  if (t_send < last_send_ns_) {
    ++counts_.rejected;
    return r;
  }
  last_seq_sent_ = s.seq;
  last_send_ns_ = t_send;
  ++counts_.sent;
  r.accepted = true;
  if (random_ && random_->burst) random_->burst->forget_before(tick_of(t_send));
  if (random_ && random_->outages) random_->outages->forget_before(t_send);

  // Drawn for every sample, lost or not, so the delay stream does not depend on the losses.
  const double delay_s = (random_ && random_->delay ? draw_delay(cfg_.delay_s, cfg_.jitter, *random_->delay) : cfg_.delay_s) +
                         cfg_.drift * std::max(s.t_send_s, 0.0);
  const Nanos delay = std::max<Nanos>(0, to_nanos(delay_s));

  Nanos t_deliver = 0;
  if (cfg_.mode == Mode::best_effort) {
    const double u = may_lose_ ? random_->loss->uniform() : 1.0;  // drawn even in an outage (fixed stream use)
    if (outage_end(t_send) || (may_lose_ && u < loss_probability(t_send))) {
      r.lost = true;
      ++counts_.lost;
      return r;
    }
    r.transmissions = 1;
    t_deliver = t_send + delay;
  } else {
    // Transmit when the link is up; every lost transmission is repeated one RTO later.
    Nanos t_tx = t_send;
    for (;;) {
      if (auto back = outage_end(t_tx)) t_tx = *back;
      ++r.transmissions;
      if (!may_lose_ || !(random_->loss->uniform() < loss_probability(t_tx))) break;
      ++counts_.retransmissions;
      t_tx += rto_ns_;
    }
    t_deliver = t_tx + delay;
    // In order (head-of-line) and at most one delivery per service interval.
    if (last_fifo_deliver_) t_deliver = std::max(t_deliver, *last_fifo_deliver_ + service_ns_);
    last_fifo_deliver_ = t_deliver;
  }
  r.t_deliver_s = to_seconds(t_deliver);
  in_flight_.push({t_deliver, s.seq, t_send, quantise(s.value, cfg_.quant)});
  return r;
}

Reading Link::read(double t_now_s) {
  Nanos now = 0;
  if (!std::isfinite(t_now_s)) {
    ++counts_.rejected;
    now = last_read_ns_.value_or(0);
  } else {
    now = to_nanos(t_now_s);
    if (last_read_ns_ && now < *last_read_ns_) {
      ++counts_.rejected;
      now = *last_read_ns_;
    }
  }
  const std::int64_t last_seq = held_ ? held_->seq : kNoSeq;

  // Everything delivered by now; the newest one is the candidate.
  std::optional<InFlight> newest;
  std::int64_t newer = 0;  // real samples delivered now that are newer than the last one read
  while (!in_flight_.empty() && in_flight_.top().t_deliver <= now) {
    const InFlight& f = in_flight_.top();
    if (f.seq >= 0) {
      ++counts_.delivered;
      latency_ns_.add(f.t_deliver - f.t_send);
      if (f.seq <= last_seq) ++counts_.late;
      else ++newer;
    }
    if (!newest || f.seq > newest->seq) newest = f;
    in_flight_.pop();
  }
  if (preroll_stream_) {
    // Virtual resting samples sent at ticks m < 0, delivered at m tick + delay_s.
    const std::int64_t m = std::min<std::int64_t>(floor_div(now - delay_ns_, tick_ns_), -1);
    if (!newest || m > newest->seq) newest = InFlight{m * tick_ns_ + delay_ns_, m, m * tick_ns_, resting_};
  }
  const bool fresh = newest && newest->seq > last_seq;
  // Of those, all but the newest (a real sample outranks every virtual resting one, seq < 0).
  if (newer > 1) counts_.superseded += newer - 1;
  if (fresh) held_ = Held{newest->value, newest->seq, newest->t_send};

  Reading out = make_reading(now, fresh);
  ++counts_.reads;
  if (fresh) {
    ++counts_.fresh_reads;
    stale_run_ = 0;
  } else {
    ++(out.has_data ? counts_.stale_reads : counts_.no_data_reads);
    longest_stale_run_ = std::max(longest_stale_run_, ++stale_run_);
  }
  if (out.source == ReadSource::sample || out.source == ReadSource::held ||
      out.source == ReadSource::predicted)
    age_ns_.add(now - held_->t_send);
  last_read_ns_ = now;
  return out;
}

Reading Link::make_reading(Nanos now, bool fresh) const {
  Reading out;
  out.fresh = fresh;
  out.value = ErrorState{};
  out.value.id = resting_.id;
  if (!held_) {
    out.age_s = to_seconds(std::max<Nanos>(now, 0));
    out.source = ReadSource::no_data;
    return out;
  }
  out.has_data = true;
  out.seq = held_->seq;
  out.age_s = to_seconds(now - held_->t_send);
  if (fresh) {
    out.value = held_->value;
    out.source = ReadSource::sample;
    return out;
  }
  switch (cfg_.stale) {
    case StalePolicy::zero:
      out.source = ReadSource::zeroed;
      break;
    case StalePolicy::hold:
      out.value = held_->value;
      out.source = ReadSource::held;
      break;
    case StalePolicy::predict:
      // Constant references and a non-rotating F: p_e' = v_e (3.81), so extrapolate linearly.
      out.value = held_->value;
      out.value.p_e_F = held_->value.p_e_F + held_->value.v_e_F * out.age_s;
      out.source = ReadSource::predicted;
      break;
  }
  return out;
}

LinkStats Link::stats() const {
  LinkStats s = counts_;
  s.latency_min_s = to_seconds(latency_ns_.min());
  s.latency_median_s = to_seconds(latency_ns_.quantile(0.5));
  s.latency_p99_s = to_seconds(latency_ns_.quantile(0.99));
  s.latency_max_s = to_seconds(latency_ns_.max());
  s.longest_outage_s = double(longest_stale_run_) * to_seconds(tick_ns_);
  s.age_median_s = to_seconds(age_ns_.quantile(0.5));
  s.age_max_s = to_seconds(age_ns_.max());
  return s;
}

}  // namespace swarmsim::netem
