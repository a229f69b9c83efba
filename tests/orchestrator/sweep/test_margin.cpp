// Bisection of swarm margin against synthetic RunOnes with known thresholds.
#include <catch2/catch.hpp>

#include <cmath>

#include "sweep_fixtures.hpp"
#include "swarmsim/sweep/grid.hpp"
#include "swarmsim/sweep/margin.hpp"
#include "swarmsim/sweep/pool.hpp"

using namespace swarmsim;
using namespace swarmsim::sweep;
using Catch::Matchers::Contains;

namespace {

RunResult collides_if(bool c) {
  RunResult r;
  r.ok = true;
  r.verdict.collisions = c ? 1 : 0;
  return r;
}

RunBatch in_process(const RunOne& run) {
  return [run](const std::vector<Scenario>& runs) {
    std::vector<RunResult> out;
    for (const Scenario& s : runs) out.push_back(run_here(s, run));
    return out;
  };
}

MarginOptions delay_options(double lo, double hi, double tol, int seeds) {
  MarginOptions o;
  o.key = "delay";
  o.lo = lo;
  o.hi = hi;
  o.tol = tol;
  o.seeds = seeds;
  return o;
}

}  // namespace

SCENARIO("margin finds the threshold of a monotone RunOne within tol", "[sweep]") {
  const Scenario base = sweep_test::short_tcp_crossing(1.0);  // seed 1
  GIVEN("collides iff delay > 0.137") {
    const RunOne run = [](const Scenario& s) { return collides_if(s.links.default_link.delay_s > 0.137); };
    for (int probes : {0, 3, 8}) {
      MarginOptions o = delay_options(0.0, 1.0, 1e-3, 2);
      o.probes = probes;
      const MarginResult m = find_margin(base, o, in_process(run));
      INFO("probes " << probes);
      REQUIRE(m.kind == MarginKind::found);
      CHECK(m.safe <= 0.137);
      CHECK(m.collides > 0.137);
      CHECK(m.collides - m.safe <= 1e-3);
      CHECK(m.violations.empty());
      REQUIRE(m.per_seed.size() == 2);
      CHECK(m.per_seed[1].seed == 2);
      // per seed: probes + 2 ends, then ceil(log2(width / tol)) halvings; the final check at `safe`
      // skips both seeds (each already ran there, their thresholds being equal)
      const double width = 1.0 / (probes + 1);
      const auto steps = std::size_t(std::ceil(std::log2(width / 1e-3)));
      CHECK(m.runs == 2 * (std::size_t(probes) + 2 + steps));
    }
  }
  GIVEN("a tol below one ulp of the bracket (1e-300): the bisection ends when the bracket has no midpoint") {
    const RunOne run = [](const Scenario& s) { return collides_if(s.links.default_link.delay_s > 0.137); };
    const MarginResult m = find_margin(base, delay_options(0.0, 1.0, 1e-300, 1), in_process(run));
    REQUIRE(m.kind == MarginKind::found);
    CHECK(std::nextafter(m.safe, 1.0) == m.collides);  // adjacent doubles around the threshold
    CHECK(m.safe <= 0.137);
    CHECK(m.collides > 0.137);
    CHECK(m.runs < 100);  // 2 ends + about 55 halvings (53-bit mantissa below 1)
  }
  GIVEN("a threshold that differs per seed: seed s collides iff delay > 0.1 + 0.05 (s - 1)") {
    const RunOne run = [](const Scenario& s) {
      return collides_if(s.links.default_link.delay_s > 0.1 + 0.05 * double(s.seed - 1));
    };
    const MarginResult m = find_margin(base, delay_options(0.0, 0.5, 1e-3, 3), in_process(run));
    THEN("each seed's bracket holds its threshold; any seed = the smallest") {
      for (const SeedMargin& s : m.per_seed) {
        const double t = 0.1 + 0.05 * double(s.seed - 1);
        CHECK((s.safe <= t && t < s.collides && s.collides - s.safe <= 1e-3));
      }
      CHECK((m.safe <= 0.1 && 0.1 < m.collides && m.collides - m.safe <= 1e-3));
      CHECK(m.violations.empty());
    }
  }
  GIVEN("the same search through forked children") {
    const RunOne run = [](const Scenario& s) { return collides_if(s.links.default_link.delay_s > 0.137); };
    const RunBatch forked = [run](const std::vector<Scenario>& runs) {
      std::vector<RunResult> out(runs.size());
      PoolOptions opt;
      opt.jobs = 2;
      run_forked(runs, run, opt, [&](std::size_t i, const RunResult& r) { out[i] = r; });
      return out;
    };
    const MarginResult m = find_margin(base, delay_options(0.0, 1.0, 0.01, 1), forked);
    CHECK((m.kind == MarginKind::found && m.safe <= 0.137 && 0.137 < m.collides && m.collides - m.safe <= 0.01));
  }
}

SCENARIO("margin reports the ends of the interval and evidence against monotonicity", "[sweep]") {
  const Scenario base = sweep_test::short_tcp_crossing(1.0);
  GIVEN("a run that always collides") {
    const MarginResult m = find_margin(base, delay_options(0.1, 0.5, 0.01, 1), in_process([](const Scenario&) {
                                         return collides_if(true);
                                       }));
    CHECK(m.kind == MarginKind::at_or_below_lo);
    CHECK(m.collides == 0.1);
  }
  GIVEN("a run that never collides") {
    const MarginResult m = find_margin(base, delay_options(0.1, 0.5, 0.01, 1), in_process([](const Scenario&) {
                                         return collides_if(false);
                                       }));
    CHECK(m.kind == MarginKind::above_hi);
    CHECK(m.safe == 0.5);
  }
  GIVEN("collisions only inside (0.3, 0.6): not monotone") {
    const RunOne run = [](const Scenario& s) {
      const double d = s.links.default_link.delay_s;
      return collides_if(d > 0.3 && d < 0.6);
    };
    MarginOptions o = delay_options(0.0, 1.0, 0.01, 1);
    o.probes = 4;  // 0, 0.2, 0.4, 0.6, 0.8, 1: collides at 0.4 only
    const MarginResult m = find_margin(base, o, in_process(run));
    THEN("the first transition is found and the violation is reported") {
      CHECK((m.safe <= 0.3 && 0.3 < m.collides && m.collides - m.safe <= 0.01));
      REQUIRE(m.violations.size() == 1);
      CHECK_THAT(m.violations[0], Contains("collides at delay=0.4 but not at delay=0.6"));
    }
  }
  GIVEN("seed 2 collides only below 0.2, seed 1 from 0.5 on") {
    const RunOne run = [](const Scenario& s) {
      const double d = s.links.default_link.delay_s;
      return collides_if(s.seed == 1 ? d >= 0.5 : d < 0.2);
    };
    MarginOptions o = delay_options(0.3, 1.0, 0.01, 2);
    o.probes = 0;
    THEN("seed 2 looks safe on [0.3, 1], but lowering lo exposes it") {
      const MarginResult m = find_margin(base, o, in_process(run));
      CHECK(m.kind == MarginKind::found);
      CHECK(m.violations.empty());
      o.lo = 0.0;
      const MarginResult m2 = find_margin(base, o, in_process(run));
      CHECK(m2.kind == MarginKind::at_or_below_lo);
      CHECK_FALSE(m2.violations.empty());
    }
  }
  THEN("bad options are errors naming the option") {
    const RunBatch never = in_process([](const Scenario&) { return collides_if(false); });
    CHECK_THROWS_WITH(find_margin(base, delay_options(0.5, 0.5, 0.01, 1), never), Contains("--lo/--hi"));
    CHECK_THROWS_WITH(find_margin(base, delay_options(0, 1, 0, 1), never), Contains("--tol"));
    CHECK_THROWS_WITH(find_margin(base, delay_options(-1, 1, 0.1, 1), never), Contains("delay: value -1 is invalid"));
    MarginOptions bad = delay_options(0, 1, 0.1, 1);
    bad.key = "nope";
    CHECK_THROWS_WITH(find_margin(base, bad, never), Contains("nope: unknown sweep key"));
    const RunBatch failing = in_process([](const Scenario&) -> RunResult { throw std::runtime_error("kaput"); });
    CHECK_THROWS_WITH(find_margin(base, delay_options(0, 1, 0.1, 1), failing),
                      Contains("run failed at delay=0 seed 1: exception: kaput"));
  }
}
