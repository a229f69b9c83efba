// The presets behave as the thesis's measurements they are built from (docs/NETEM.md).
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>

#include "harness.hpp"
#include "swarmsim/netem/presets.hpp"

using namespace swarmsim;
using namespace swarmsim::netem;
using namespace swarmsim::netem::test;

TEST_CASE("every preset is valid and named", "[netem][presets]") {
  for (const auto& name : preset_names()) {
    INFO(name);
    CHECK_FALSE(check(preset(name)).has_value());
    CHECK(preset(name).preset == name);
  }
  CHECK(preset("ideal") == LinkConfig{});
  CHECK_THROWS_WITH(preset("thesis-tcpp"), Catch::Contains("thesis-tcp"));
}

TEST_CASE("thesis-tcp: after the start-up window a constant 0.25-0.26 s delay, signal as sent", "[netem][presets]") {
  Link link(preset("thesis-tcp"), derive_seed(1, 1, 2), kTick);
  const Trace tr = run(link, 6000);  // 30 s
  // Delivery = transmission + 0.25 + U[0, 4 ms); reads on 5 ms ticks: age in [0.25, 0.255].
  // Retransmissions of the window (p = 0.5 until 3 s, RTO 0.2 s) are over by 3.2 + 0.254 s.
  std::int64_t fresh_after = 0;
  for (std::int64_t k = 700; k < 6000; ++k) {
    const Reading& r = tr.reads[std::size_t(k)];
    if (!r.fresh) continue;
    ++fresh_after;
    REQUIRE(r.age_s >= 0.25 - 1e-12);
    REQUIRE(r.age_s <= 0.255 + 1e-12);
    // Quantised to 1 mm: the sender's value within half a step.
    const Vec3 sent = sample_at(r.seq).value.p_e_F;
    REQUIRE((r.value.p_e_F - sent).cwiseAbs().maxCoeff() <= 0.0005 + 1e-12);
  }
  CHECK(fresh_after > 5000);  // only dropouts (about 1 per 20 s) interrupt it
  CHECK(link.stats().lost == 0);
  CHECK(link.stats().retransmissions > 0);  // the start-up window
}

TEST_CASE("thesis-tcp-backlog: the delay never drops below the 2 s backlog and stays constant", "[netem][presets]") {
  Link link(preset("thesis-tcp-backlog"), derive_seed(1, 1, 2), kTick);
  const Trace tr = run(link, 6000);
  std::vector<double> ages;
  for (std::int64_t k = 0; k < 6000; ++k) {
    const Reading& r = tr.reads[std::size_t(k)];
    REQUIRE(r.age_s >= 2.0 - 1e-12);
    if (k >= 1000 && r.fresh) ages.push_back(r.age_s);
  }
  // Served at the production rate: once the queue sets the pace, one sample per tick, same age.
  REQUIRE(ages.size() > 4000);
  CHECK(*std::max_element(ages.begin(), ages.end()) - *std::min_element(ages.begin(), ages.end()) < 1e-9);
}

TEST_CASE("thesis-udp: time-varying delay, reordering, stretching", "[netem][presets]") {
  Link link(preset("thesis-udp"), derive_seed(1, 1, 2), kTick);
  const Trace tr = run(link, 6000);
  const LinkStats s = link.stats();
  CHECK(s.late > 0);                          // reordered
  // Latency = 0.05 + lognormal jitter (median 0.02) + 0.1 t_send. The sample read last, sent at T (about
  // 29.95 / 1.1 = 27.2 s), was delivered with latency >= 0.05 + 0.1 T; among the first 20 samples (t_send <= 0.1 s)
  // one has jitter below the median (all above: 2^-20), so the minimum is at most 0.05 + 0.02 + 0.01.
  const double T = t_of(tr.reads.back().seq);
  CHECK(s.latency_min_s >= 0.05);
  CHECK(s.latency_min_s <= 0.08);
  CHECK(s.latency_max_s >= 0.05 + 0.1 * T);
  // A delivered sample has t_send + latency <= 30 s, so latency <= (0.05 + J + 0.1 * 30) / 1.1 with J below
  // 0.02 e^5 (5 sigma; 6000 samples exceed it with probability 2e-3).
  CHECK(s.latency_max_s <= (0.05 + 0.02 * std::exp(5.0) + 3.0) / 1.1);
  CHECK(s.latency_max_s - s.latency_min_s >= 0.1 * T - 0.03);  // the stretch: about 2.7 s of the drift's 3 s
  CHECK(s.lost > 0);
  // The receiver at 30 s is about 30 / 1.1 s into the sender's stream.
  CHECK(t_of(tr.reads.back().seq) == Approx((30.0 - 0.05) / 1.1).margin(0.5));
}
