#pragma once
// One directed link i -> j, applied at the receiver in simulated time. Every decision is a pure
// function of (config, seed, tick, the sequence of preroll/send/read calls): no clocks, so the
// inproc and the distributed lockstep backends get the same deliveries. Model: docs/NETEM.md.
//
// Per tick the simulation calls, for each link, send(sample of this tick) and then read(t).
// An `ideal` link returns at read(t_k) the sample sent at t_k, untouched, fresh, age 0.
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <queue>
#include <vector>

#include "swarmsim/core/types.hpp"
#include "swarmsim/netem/channel.hpp"
#include "swarmsim/netem/link_config.hpp"
#include "swarmsim/netem/log_histogram.hpp"
#include "swarmsim/netem/rng.hpp"

namespace swarmsim::netem {

inline constexpr std::int64_t kNoSeq = std::numeric_limits<std::int64_t>::min();

// What the sender publishes at its tick seq (seq >= 0, t_send_s = its simulated time [s]).
struct Sample {
  ErrorState value;
  std::int64_t seq = 0;
  double t_send_s = 0.0;
};

// Where Reading::value came from.
enum class ReadSource {
  sample,     // fresh: the newest sample delivered since the previous read
  held,       // stale, policy hold: the last sample read
  predicted,  // stale, policy predict: p_e + v_e * age_s, v_e held
  zeroed,     // stale, policy zero: p_e = v_e = 0 (the receiver sees the sender at its reference)
  no_data     // nothing ever received (initial none, or everything so far lost/late): zeros
};

// What the receiving agent uses at a tick.
struct Reading {
  ErrorState value;   // id is the sender's in every case
  bool fresh = false; // a sample newer than the last one read was delivered since the previous read
  double age_s = 0.0; // t_now - t_send of the newest sample read so far (also for held, predicted
                      // and zeroed); with no data: time since the link started, max(t_now, 0)
  std::int64_t seq = kNoSeq;  // seq of that sample (negative: a pre-roll/backlog sample); kNoSeq if none
  bool has_data = false;      // some sample has been read (value may still be zeroed)
  ReadSource source = ReadSource::no_data;
};

// The channel's decision for one send().
struct SendResult {
  bool accepted = false;                 // false: refused (see Link::send), nothing sent
  bool lost = false;                     // best_effort only
  std::optional<double> t_deliver_s;     // when the receiver may read it (on the channel's 1 ns
                                         // grid); nullopt if lost or refused
  int transmissions = 0;                 // reliable_fifo: 1 + retransmissions
};

// Counters over real samples (seq >= 0); pre-roll and backlog samples are not counted.
struct LinkStats {
  std::int64_t sent = 0;             // accepted by send()
  std::int64_t rejected = 0;         // send()/read() calls refused (order, non-finite, no preroll)
  std::int64_t lost = 0;             // best_effort: dropped by the channel
  std::int64_t retransmissions = 0;  // reliable_fifo: transmissions lost and repeated after an RTO
  std::int64_t delivered = 0;        // reached the receiver by the last read
  std::int64_t superseded = 0;       // delivered together with a newer one by the same read
  std::int64_t late = 0;             // delivered after a newer sample had been read (reordered)
  std::int64_t reads = 0, fresh_reads = 0, stale_reads = 0, no_data_reads = 0;
  // Latency t_deliver - t_send of delivered samples [s]; all 0 if delivered == 0.
  double latency_min_s = 0.0, latency_median_s = 0.0, latency_p99_s = 0.0, latency_max_s = 0.0;
  double longest_outage_s = 0.0;     // longest run of consecutive non-fresh reads x tick
  // Age of the value used (reads from a sample, held or predicted) [s]; 0 if none.
  double age_median_s = 0.0, age_max_s = 0.0;
};

// True if a link of this config draws no random number (no jitter, nothing that can lose a
// transmission, no random dropouts): it then behaves the same for every seed, so links of this
// config that get the same calls give the same readings and statistics.
bool deterministic(const LinkConfig& cfg);

class Link {
 public:
  // Throws std::invalid_argument for an invalid config (validate()) or tick_s not > 0.
  // seed: derive_seed(scenario_seed, from, to). tick_s: the control period (200 Hz: 0.005 s).
  Link(const LinkConfig& cfg, std::uint64_t seed, double tick_s);

  // Before t = 0 and before the first send (always; cfg.initial decides what it does): the
  // sender's resting sample. preroll: the receiver has been getting it through the constant
  // delay, so for t < delay_s it reads it fresh, aged delay_s (to the tick). With a backlog it
  // fills the queue. False (and ignored) if called twice, after send(), or non-finite.
  bool preroll(const ErrorState& resting);

  // Once per sender tick, seq strictly increasing, t_send non-decreasing. Refused (counted in
  // rejected, nothing sent) before preroll(), out of order, negative seq or non-finite values.
  SendResult send(const Sample& s);

  // At the receiver's tick, t_now_s non-decreasing: the newest delivered sample with delivery
  // time <= t_now if it is newer than the last one read, else the stale policy.
  Reading read(double t_now_s);

  LinkStats stats() const;
  // The running counts of stats() (sent, lost, late, reads, ...) without its latency and age
  // figures: cheap enough to take every tick (the per-tick link record, docs/RESULTS.md).
  const LinkStats& counts() const { return counts_; }
  const LinkConfig& config() const { return cfg_; }
  // The value of the newest sample read so far (zeros before the first).
  ErrorState last_read() const { return held_ ? held_->value : ErrorState{}; }

 private:
  struct InFlight {
    Nanos t_deliver;
    std::int64_t seq;
    Nanos t_send;
    ErrorState value;
  };
  struct Later {
    bool operator()(const InFlight& a, const InFlight& b) const {
      return a.t_deliver != b.t_deliver ? a.t_deliver > b.t_deliver : a.seq > b.seq;
    }
  };
  struct Held {
    ErrorState value;
    std::int64_t seq;
    Nanos t_send;
  };

  double loss_probability(Nanos t);          // only when may_lose_
  std::optional<Nanos> outage_end(Nanos t);  // nullopt without dropouts
  std::int64_t tick_of(Nanos t) const;
  Reading make_reading(Nanos now, bool fresh) const;

  // The random elements, made only for a config that uses them (an mt19937_64 is 2.5 kB), each from
  // its own sub-stream of the seed, so leaving one out moves no draw of the others.
  struct Random {
    std::optional<Rng> delay, loss;           // jitter; i.i.d., burst and start-up losses
    std::optional<GilbertElliott> burst;      // the chain, if it can leave `good`
    std::optional<OutageSchedule> outages;    // scheduled or random dropouts
  };

  LinkConfig cfg_;
  Nanos tick_ns_, delay_ns_, service_ns_, rto_ns_, startup_end_ns_;
  std::int64_t backlog_samples_;
  bool may_lose_;  // some transmission can be lost (else no loss draw is made: it could not matter)
  std::unique_ptr<Random> random_;  // null: none of them

  bool prerolled_ = false;
  bool preroll_stream_ = false;  // initial preroll without backlog: virtual resting samples
  ErrorState resting_;
  std::int64_t last_seq_sent_ = kNoSeq;
  Nanos last_send_ns_ = std::numeric_limits<Nanos>::min();
  std::optional<Nanos> last_fifo_deliver_;
  std::priority_queue<InFlight, std::vector<InFlight>, Later> in_flight_;

  std::optional<Held> held_;
  std::optional<Nanos> last_read_ns_;

  LinkStats counts_;
  std::int64_t stale_run_ = 0, longest_stale_run_ = 0;
  LogHistogram latency_ns_, age_ns_;
};

}  // namespace swarmsim::netem
