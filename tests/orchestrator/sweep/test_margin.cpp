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
using swarmsim::sweep_test::delay_options;

namespace {

RunResult collides_if(bool c) {
  RunResult r;
  r.ok = true;
  r.verdict.collisions = c ? 1 : 0;
  return r;
}

RunBatch in_process(const RunOne& run) {
  return [run](std::size_t n, const ScenarioAt& scenario) {
    std::vector<RunResult> out;
    for (std::size_t i = 0; i < n; ++i) out.push_back(run_here(scenario(i), run));
    return out;
  };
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
      CHECK(m.unsafe > 0.137);
      CHECK(m.unsafe - m.safe <= 1e-3);
      CHECK(m.non_monotone.empty());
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
    CHECK(std::nextafter(m.safe, 1.0) == m.unsafe);  // adjacent doubles around the threshold
    CHECK(m.safe <= 0.137);
    CHECK(m.unsafe > 0.137);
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
        CHECK((s.safe <= t && t < s.unsafe && s.unsafe - s.safe <= 1e-3));
      }
      CHECK((m.safe <= 0.1 && 0.1 < m.unsafe && m.unsafe - m.safe <= 1e-3));
      CHECK(m.non_monotone.empty());
    }
  }
  GIVEN("the same search through forked children") {
    const RunOne run = [](const Scenario& s) { return collides_if(s.links.default_link.delay_s > 0.137); };
    const RunBatch forked = [run](std::size_t n, const ScenarioAt& scenario) {
      std::vector<RunResult> out(n);
      PoolOptions opt;
      opt.jobs = 2;
      run_forked(n, scenario, run, opt, [&](std::size_t i, const RunResult& r) { out[i] = r; });
      return out;
    };
    const MarginResult m = find_margin(base, delay_options(0.0, 1.0, 0.01, 1), forked);
    CHECK((m.kind == MarginKind::found && m.safe <= 0.137 && 0.137 < m.unsafe && m.unsafe - m.safe <= 0.01));
  }
}

SCENARIO("margin reports the ends of the interval and evidence against monotonicity", "[sweep]") {
  const Scenario base = sweep_test::short_tcp_crossing(1.0);
  GIVEN("a run that always collides") {
    const MarginResult m = find_margin(base, delay_options(0.1, 0.5, 0.01, 1), in_process([](const Scenario&) {
                                         return collides_if(true);
                                       }));
    CHECK(m.kind == MarginKind::at_or_below_lo);
    CHECK(m.unsafe == 0.1);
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
      CHECK((m.safe <= 0.3 && 0.3 < m.unsafe && m.unsafe - m.safe <= 0.01));
      // one seed: its own fall and the count's (1 of 1 -> 0 of 1), both between the run values 0.4 and 0.6
      REQUIRE(m.non_monotone.size() == 2);
      CHECK_THAT(m.non_monotone[0].text, Contains("seed 1 is not safe (collided) at delay=0.4 but safe at delay=0.6"));
      CHECK(m.non_monotone[1].seed == std::nullopt);
      CHECK((m.non_monotone[1].unsafe_below == 1 && m.non_monotone[1].unsafe_above == 0));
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
      CHECK(m.non_monotone.empty());
      o.lo = 0.0;
      const MarginResult m2 = find_margin(base, o, in_process(run));
      CHECK(m2.kind == MarginKind::at_or_below_lo);
      CHECK_FALSE(m2.non_monotone.empty());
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
