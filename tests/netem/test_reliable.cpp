// reliable_fifo: in order, never lost; backlog served at the service rate; head-of-line blocking
// behind a retransmission; outages hold the queue. Expected times are derived by hand from
// delivery_k = max(transmitted_k + delay, delivery_{k-1} + 1 / service_rate).
#include <catch2/catch.hpp>
#include <cmath>

#include "harness.hpp"

using namespace swarmsim;
using namespace swarmsim::netem;
using namespace swarmsim::netem::test;

namespace {
LinkConfig fifo() {
  LinkConfig c;
  c.mode = Mode::reliable_fifo;
  return c;
}
std::int64_t latency_ns(const Trace& tr, std::int64_t k) {
  return ns_of(*tr.sends[std::size_t(k)].t_deliver_s) - ns_of(t_of(k));
}
}  // namespace

TEST_CASE("backlog B with service rate = production rate: every sample is B late", "[netem][reliable]") {
  // Thesis 4.2.3: packets queued before the second drone connected, then served oldest first at
  // 200 Hz, the rate they were made at, so the 2 s never drained. delivery_k = t_k + max(D, B).
  for (const double D : {0.0, 0.25}) {
    LinkConfig c = fifo();
    c.delay_s = D;
    c.service_rate_hz = 200.0;
    c.backlog_s = 2.0;
    Link link(c, 1, kTick);
    const Trace tr = run(link, 2000);
    INFO("delay_s = " << D);
    for (std::int64_t k = 0; k < 1600; ++k) REQUIRE(latency_ns(tr, k) == 2'000'000'000);
    // From t = 0 the receiver reads the queued resting samples, one per tick, each 2 s old.
    for (std::int64_t k = 0; k < 2000; ++k) {
      const Reading& r = tr.reads[std::size_t(k)];
      REQUIRE(r.fresh);
      REQUIRE(r.seq == k - 400);
      REQUIRE(r.age_s == Approx(2.0).margin(1e-12));
      if (k < 400) REQUIRE(r.value.p_e_F == resting().p_e_F);
    }
    CHECK(link.stats().latency_min_s == Approx(2.0).margin(1e-12));
    CHECK(link.stats().latency_max_s == Approx(2.0).margin(1e-12));
  }
}

TEST_CASE("service rate below production: deliveries spaced 1 / rate, delay grows", "[netem][reliable]") {
  LinkConfig c = fifo();
  c.delay_s = 0.02;
  c.service_rate_hz = 100.0;  // half the production rate
  Link link(c, 1, kTick);
  const Trace tr = run(link, 1000);
  // delivery_k = max(t_k + D, delivery_{k-1} + 0.01) = D + 0.01 k since 0.005 k + D <= D + 0.01 k.
  for (std::int64_t k = 0; k < 1000; ++k)
    REQUIRE(ns_of(*tr.sends[std::size_t(k)].t_deliver_s) == ns_of(0.02) + k * 10'000'000);
}

TEST_CASE("a retransmitted loss blocks the samples behind it (head-of-line)", "[netem][reliable]") {
  // Start-up window of one tick with loss 1: only the transmission at t = 0 is lost; it is
  // repeated at RTO = 0.2 s (outside the window) and arrives at 0.25 s. Samples 1..40 arrive
  // from 0.055 s on but wait behind it; sample 41 (sent 0.205 s) arrives at 0.255 s.
  LinkConfig c = fifo();
  c.delay_s = 0.05;
  c.rto_s = 0.2;
  c.startup = {kTick, 1.0};
  c.stale = StalePolicy::zero;  // the reads below are zeroed while nothing new comes
  Link link(c, 1, kTick);
  const Trace tr = run(link, 200);
  CHECK(tr.sends[0].transmissions == 2);
  for (std::int64_t k = 0; k <= 40; ++k) REQUIRE(ns_of(*tr.sends[std::size_t(k)].t_deliver_s) == 250'000'000);
  for (std::int64_t k = 41; k < 200; ++k) {
    REQUIRE(tr.sends[std::size_t(k)].transmissions == 1);
    REQUIRE(latency_ns(tr, k) == 50'000'000);
  }
  // Reads: pre-roll for t < 0.05, nothing new in [0.05, 0.25), then sample 40 (41 arrived at once).
  for (std::int64_t k = 0; k < 10; ++k) REQUIRE(tr.reads[std::size_t(k)].fresh);
  for (std::int64_t k = 10; k < 50; ++k) REQUIRE(tr.reads[std::size_t(k)].source == ReadSource::zeroed);
  CHECK(tr.reads[50].seq == 40);
  CHECK(tr.reads[50].age_s == Approx(0.05).margin(1e-12));
  const LinkStats s = link.stats();
  CHECK(s.retransmissions == 1);
  CHECK(s.lost == 0);
  CHECK(s.superseded == 40);  // seqs 0..39 arrived with 40
  CHECK(s.longest_outage_s == Approx(0.2).margin(1e-12));
}

TEST_CASE("an outage holds the queue: nothing is lost, everything sent in it arrives after it", "[netem][reliable]") {
  LinkConfig c = fifo();
  c.delay_s = 0.05;
  c.dropouts = {{1.0, 0.3}};
  Link link(c, 1, kTick);
  const Trace tr = run(link, 400);
  for (std::int64_t k = 0; k < 400; ++k) {
    const std::int64_t d = ns_of(*tr.sends[std::size_t(k)].t_deliver_s);
    if (k >= 200 && k < 260) REQUIRE(d == 1'350'000'000);  // transmitted at 1.3 s
    else REQUIRE(latency_ns(tr, k) == 50'000'000);
  }
  CHECK(link.stats().lost == 0);
  CHECK(link.stats().delivered == 400 - 10);  // the last 10 are still in flight at t = 1.995 s
}

TEST_CASE("reliable_fifo never loses: losses cost geometric numbers of retransmissions", "[netem][reliable]") {
  LinkConfig c = fifo();
  c.delay_s = 0.1;
  c.loss = 0.3;
  c.rto_s = 0.02;
  c.jitter.dist = JitterDist::uniform;
  c.jitter.b_s = 0.02;
  c.random_dropouts = {0.2, 0.3};
  const std::int64_t n = 100000;
  Link link(c, derive_seed(2, 1, 2), kTick);
  const Trace tr = run(link, n);
  double last = -1.0;
  for (std::int64_t k = 0; k < n; ++k) {
    const SendResult& r = tr.sends[std::size_t(k)];
    REQUIRE(r.t_deliver_s.has_value());
    REQUIRE(!r.lost);
    REQUIRE(*r.t_deliver_s >= last);  // in order
    REQUIRE(*r.t_deliver_s >= t_of(k) + 0.1 - 1e-9);
    last = *r.t_deliver_s;
  }
  // Fresh reads use strictly increasing seqs with no gaps skipped backwards.
  std::int64_t prev = kNoSeq;
  for (const Reading& r : tr.reads)
    if (r.fresh) {
      REQUIRE(r.seq > prev);
      prev = r.seq;
    }
  // Retransmissions per sample ~ Geometric failures: mean p/(1-p), variance p/(1-p)^2.
  const double p = 0.3, mean = p / (1 - p), var = p / ((1 - p) * (1 - p));
  const double per_sample = double(link.stats().retransmissions) / double(n);
  CHECK(std::abs(per_sample - mean) < 5.0 * std::sqrt(var / double(n)));
  CHECK(link.stats().lost == 0);
  CHECK(link.stats().late == 0);
}
