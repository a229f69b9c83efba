// What the receiver reads: ideal pass-through to the bit, fresh semantics, stale policies and
// the initial state, each checked against its definition in link.hpp.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <limits>

#include "harness.hpp"

using namespace swarmsim;
using namespace swarmsim::netem;
using namespace swarmsim::netem::test;

namespace {
bool same_bits(const ErrorState& a, const ErrorState& b) {
  return a.id == b.id && std::memcmp(a.p_e_F.data(), b.p_e_F.data(), 3 * sizeof(double)) == 0 &&
         std::memcmp(a.v_e_F.data(), b.v_e_F.data(), 3 * sizeof(double)) == 0;
}
}  // namespace

SCENARIO("an ideal link hands over the sample of this tick, bit for bit", "[netem][read]") {
  GIVEN("the ideal default config and awkward values") {
    Link link(LinkConfig{}, 42, kTick);
    REQUIRE(link.preroll(resting()));
    const double awkward[] = {-0.0, std::numeric_limits<double>::denorm_min(), 1e308, -1e-300,
                              0.1, 1.0 / 3.0, -123456.789, std::nextafter(1.0, 2.0)};
    THEN("read(t_k) after send(sample k) returns sample k untouched, fresh, age 0") {
      for (std::int64_t k = 0; k < 2000; ++k) {
        Sample s = sample_at(k);
        for (int i = 0; i < 3; ++i) {
          s.value.p_e_F[i] = awkward[(k + i) % 8] * (k % 3 == 0 ? -1.0 : 1.0);
          s.value.v_e_F[i] = awkward[(k + 3 + i) % 8];
        }
        const SendResult sr = link.send(s);
        REQUIRE(sr.accepted);
        REQUIRE(ns_of(*sr.t_deliver_s) == ns_of(s.t_send_s));  // channel times: whole ns
        const Reading r = link.read(s.t_send_s);
        REQUIRE(r.fresh);
        REQUIRE(r.has_data);
        REQUIRE(r.seq == k);
        REQUIRE(r.age_s == 0.0);
        REQUIRE(r.source == ReadSource::sample);
        REQUIRE(same_bits(r.value, s.value));
      }
      const LinkStats st = link.stats();
      CHECK(st.lost == 0);
      CHECK(st.stale_reads == 0);
      CHECK(st.latency_max_s == 0.0);
      CHECK(st.age_max_s == 0.0);
    }
  }
}

SCENARIO("a constant delay longer than the tick still gives a fresh sample every tick", "[netem][read]") {
  GIVEN("delay 12.5 ms (2.5 ticks), stale = zero") {
    LinkConfig c;
    c.delay_s = 0.0125;
    Link link(c, 1, kTick);
    const Trace tr = run(link, 1000);
    THEN("every read is fresh (never zeroed); from t >= delay the age is 15 ms (delay up to the tick)") {
      for (std::int64_t k = 0; k < 1000; ++k) {
        const Reading& r = tr.reads[std::size_t(k)];
        REQUIRE(r.fresh);
        // Newest sample sent at or before t - delay: m = floor((t - 0.0125) / tick) -> age 15 ms.
        REQUIRE(r.age_s == Approx(0.015).margin(1e-12));
        REQUIRE(r.seq == k - 3);
      }
    }
  }
}

SCENARIO("stale policies during a dropout", "[netem][read]") {
  // best_effort, dropout [0.5, 0.6): samples 100..119 are lost; reads 100..119 see nothing new.
  auto make = [](StalePolicy p) {
    LinkConfig c;
    c.dropouts = {{0.5, 0.1}};
    c.stale = p;
    return c;
  };
  const ErrorState last = sample_at(99).value;
  WHEN("zero") {
    Link link(make(StalePolicy::zero), 1, kTick);
    const Trace tr = run(link, 200);
    THEN("p_e = v_e = 0 with the sender's id, and the age of the last sample read") {
      for (std::int64_t k = 100; k < 120; ++k) {
        const Reading& r = tr.reads[std::size_t(k)];
        REQUIRE(!r.fresh);
        REQUIRE(r.has_data);
        REQUIRE(r.source == ReadSource::zeroed);
        REQUIRE(r.value.id == last.id);
        REQUIRE(r.value.p_e_F == Vec3::Zero());
        REQUIRE(r.value.v_e_F == Vec3::Zero());
        REQUIRE(r.seq == 99);
        REQUIRE(r.age_s == Approx(double(k - 99) * kTick).margin(1e-12));
      }
      CHECK(tr.reads[120].fresh);
      CHECK(tr.reads[120].seq == 120);
    }
  }
  WHEN("hold") {
    Link link(make(StalePolicy::hold), 1, kTick);
    const Trace tr = run(link, 200);
    THEN("the last sample read, unchanged") {
      for (std::int64_t k = 100; k < 120; ++k) {
        REQUIRE(tr.reads[std::size_t(k)].source == ReadSource::held);
        REQUIRE(same_bits(tr.reads[std::size_t(k)].value, last));
      }
    }
  }
  WHEN("predict") {
    Link link(make(StalePolicy::predict), 1, kTick);
    const Trace tr = run(link, 200);
    THEN("p_e + v_e * age with v_e held") {
      for (std::int64_t k = 100; k < 120; ++k) {
        const Reading& r = tr.reads[std::size_t(k)];
        const double age = double(k - 99) * kTick;
        REQUIRE(r.source == ReadSource::predicted);
        for (int i = 0; i < 3; ++i) {
          REQUIRE(r.value.p_e_F[i] == Approx(last.p_e_F[i] + last.v_e_F[i] * age).margin(1e-12));
          REQUIRE(r.value.v_e_F[i] == last.v_e_F[i]);
        }
      }
    }
  }
}

SCENARIO("initial state: preroll vs none", "[netem][read]") {
  LinkConfig c;
  c.delay_s = 0.1;  // 20 ticks
  GIVEN("initial = preroll") {
    c.initial = Initial::preroll;
    Link link(c, 1, kTick);
    const Trace tr = run(link, 40);
    THEN("for t < delay the resting sample, fresh every tick, aged by the delay; then sample 0") {
      for (std::int64_t k = 0; k < 20; ++k) {
        const Reading& r = tr.reads[std::size_t(k)];
        REQUIRE(r.fresh);
        REQUIRE(r.has_data);
        REQUIRE(r.seq < 0);
        REQUIRE(same_bits(r.value, resting()));
        REQUIRE(r.age_s == Approx(0.1).margin(1e-12));
      }
      CHECK(tr.reads[20].seq == 0);
      CHECK(tr.reads[20].age_s == Approx(0.1).margin(1e-12));
      CHECK(link.stats().stale_reads == 0);
    }
  }
  GIVEN("initial = none") {
    c.initial = Initial::none;
    c.stale = StalePolicy::hold;  // even hold has nothing to hold
    Link link(c, 1, kTick);
    const Trace tr = run(link, 40);
    THEN("until the first delivery: no data, zeros with the sender's id, age = time since t = 0") {
      for (std::int64_t k = 0; k < 20; ++k) {
        const Reading& r = tr.reads[std::size_t(k)];
        REQUIRE(!r.fresh);
        REQUIRE(!r.has_data);
        REQUIRE(r.source == ReadSource::no_data);
        REQUIRE(r.seq == kNoSeq);
        REQUIRE(r.value.id == resting().id);
        REQUIRE(r.value.p_e_F == Vec3::Zero());
        REQUIRE(r.age_s == Approx(t_of(k)).margin(1e-12));
        REQUIRE(std::isfinite(r.age_s));
      }
      CHECK(tr.reads[20].fresh);
      CHECK(link.stats().no_data_reads == 20);
    }
  }
}

SCENARIO("bad calls are refused with a status, never an exception", "[netem][read]") {
  Link link(LinkConfig{}, 1, kTick);
  WHEN("send before preroll") { CHECK_FALSE(link.send(sample_at(0)).accepted); }
  WHEN("out of order, NaN, or preroll twice") {
    REQUIRE(link.preroll(resting()));
    CHECK_FALSE(link.preroll(resting()));
    CHECK(link.send(sample_at(5)).accepted);
    CHECK_FALSE(link.send(sample_at(5)).accepted);
    CHECK_FALSE(link.send(sample_at(4)).accepted);
    Sample bad = sample_at(6);
    bad.value.v_e_F.x() = std::nan("");
    CHECK_FALSE(link.send(bad).accepted);
    const Reading r = link.read(std::nan(""));
    CHECK(std::isfinite(r.age_s));
    CHECK(link.stats().rejected == 5);
    CHECK(link.stats().sent == 1);
  }
}
