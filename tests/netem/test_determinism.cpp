// Channel decisions are a pure function of (config, seed, calls): same seed -> same deliveries;
// another seed -> others; one parameter swept -> the other decisions' draws unchanged.
#include <catch2/catch.hpp>

#include "harness.hpp"
#include "swarmsim/netem/presets.hpp"

using namespace swarmsim;
using namespace swarmsim::netem;
using namespace swarmsim::netem::test;

namespace {
bool same(const Trace& a, const Trace& b) {
  if (a.sends.size() != b.sends.size()) return false;
  for (std::size_t i = 0; i < a.sends.size(); ++i) {
    const auto &x = a.sends[i], &y = b.sends[i];
    if (x.lost != y.lost || x.t_deliver_s != y.t_deliver_s || x.transmissions != y.transmissions)
      return false;
    const auto &r = a.reads[i], &s = b.reads[i];
    if (r.seq != s.seq || r.fresh != s.fresh || r.age_s != s.age_s || r.value.p_e_F != s.value.p_e_F)
      return false;
  }
  return true;
}
}  // namespace

TEST_CASE("same seed, same delivery sequence; another seed, another", "[netem][determinism]") {
  for (const std::string name : {"thesis-tcp", "thesis-udp", "thesis-tcp-backlog"}) {
    INFO(name);
    const LinkConfig c = preset(name);
    Link a(c, derive_seed(9, 1, 2), kTick), b(c, derive_seed(9, 1, 2), kTick);
    Link other(c, derive_seed(9, 2, 1), kTick);
    const Trace ta = run(a, 6000), tb = run(b, 6000), to = run(other, 6000);
    CHECK(same(ta, tb));
    CHECK_FALSE(same(ta, to));
  }
}

TEST_CASE("sweeping the loss leaves the delays of the delivered samples unchanged", "[netem][determinism]") {
  LinkConfig lo = preset("thesis-udp"), hi = lo;
  hi.loss = 0.2;
  Link a(lo, 5, kTick), b(hi, 5, kTick);
  const Trace ta = run(a, 4000, false), tb = run(b, 4000, false);
  std::size_t both = 0;
  for (std::size_t i = 0; i < ta.sends.size(); ++i) {
    // One loss draw per sample compared with p: a higher p loses a superset.
    if (ta.sends[i].lost) REQUIRE(tb.sends[i].lost);
    if (!ta.sends[i].lost && !tb.sends[i].lost) {
      REQUIRE(ta.sends[i].t_deliver_s == tb.sends[i].t_deliver_s);
      ++both;
    }
  }
  CHECK(both > 2000);
}
