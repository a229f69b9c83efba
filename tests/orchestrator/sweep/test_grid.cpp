// Grid axes, their cartesian product, and the runs of a plan (points x seeds).
#include <catch2/catch.hpp>

#include <set>

#include "sweep_fixtures.hpp"
#include "swarmsim/sweep/grid.hpp"

using namespace swarmsim;
using namespace swarmsim::sweep;
using Catch::Matchers::Contains;

namespace {
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const SweepError& e) {
    return e.what();
  }
  return "(no error)";
}
}  // namespace

TEST_CASE("an axis is KEY=v1,v2,... with finite numbers", "[sweep]") {
  const Axis a = parse_axis("delay=0,0.05,1e-1,-0.5");
  CHECK(a.key == "delay");
  CHECK(a.values == std::vector<double>{0.0, 0.05, 0.1, -0.5});
  CHECK_THAT(error_of([] { parse_axis("delay"); }), Contains("expected KEY=v1,v2"));
  CHECK_THAT(error_of([] { parse_axis("delay="); }), Contains("delay: no values"));
  CHECK_THAT(error_of([] { parse_axis("loss=0.1,,0.2"); }), Contains("loss: '' is not a number"));
  CHECK_THAT(error_of([] { parse_axis("loss=0.1,abc"); }), Contains("loss: 'abc' is not a number"));
  CHECK_THAT(error_of([] { parse_axis("loss=0.1x"); }), Contains("'0.1x' is not a number"));
  CHECK_THAT(error_of([] { parse_axis("loss=inf"); }), Contains("loss: value must be finite"));
}

SCENARIO("the grid is the cartesian product of the axes, last axis fastest", "[sweep]") {
  GIVEN("axes of 4, 5 and 3 values") {
    const std::vector<Axis> axes{{"k_avoid", {0, 0.25, 0.5, 1}}, {"delay", {0, 0.05, 0.1, 0.2, 0.4}}, {"loss", {0, 0.05, 0.2}}};
    const auto g = expand_grid(axes);
    THEN("there are 4 * 5 * 3 points, each combination exactly once") {
      REQUIRE(g.size() == 60);
      std::set<std::vector<double>> distinct(g.begin(), g.end());
      CHECK(distinct.size() == 60);
      for (const auto& p : g) {
        REQUIRE(p.size() == 3);
        for (std::size_t i = 0; i < 3; ++i)
          CHECK(std::count(axes[i].values.begin(), axes[i].values.end(), p[i]) == 1);
      }
    }
    THEN("point index = (i0 * 5 + i1) * 3 + i2") {
      for (std::size_t i0 = 0; i0 < 4; ++i0)
        for (std::size_t i1 = 0; i1 < 5; ++i1)
          for (std::size_t i2 = 0; i2 < 3; ++i2)
            CHECK(g[(i0 * 5 + i1) * 3 + i2] ==
                  std::vector<double>{axes[0].values[i0], axes[1].values[i1], axes[2].values[i2]});
    }
  }
  GIVEN("no axes") {
    THEN("one point without values") { CHECK(expand_grid({}) == std::vector<std::vector<double>>{{}}); }
  }
}

SCENARIO("a plan has points x seeds runs, seeds = scenario seed + i", "[sweep]") {
  Scenario base = sweep_test::short_tcp_crossing(1.0);
  base.seed = 40;
  const SweepPlan plan = make_plan(base, {{"k_avoid", {0, 0.5}}, {"delay", {0.1, 0.2, 0.3}}}, 4);
  REQUIRE(plan.points == 6);
  REQUIRE(plan.runs.size() == 24);
  CHECK(plan.flying_ids == std::vector<DroneId>{1, 2});
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    const RunSpec& r = plan.runs[i];
    CHECK(r.point == i / 4);
    CHECK(r.seed == 40 + i % 4);
    CHECK(r.scenario.seed == r.seed);
    CHECK(r.scenario.drones[0].gains.k_avoid == r.values[0]);
    CHECK(r.scenario.links.default_link.delay_s == r.values[1]);
  }
}

TEST_CASE("bad sweep input names the key and exits before any run", "[sweep]") {
  const Scenario base = sweep_test::short_tcp_crossing(1.0);
  CHECK_THAT(error_of([&] { make_plan(base, {{"bogus", {1}}}, 1); }), Contains("bogus: unknown sweep key"));
  CHECK_THAT(error_of([&] { make_plan(base, {{"delay", {1}}, {"delay", {2}}}, 1); }), Contains("delay: given twice"));
  CHECK_THAT(error_of([&] { make_plan(base, {{"loss", {0.1, 1.5}}}, 1); }),
             Contains("loss: value 1.5 is invalid") && Contains("loss"));
  CHECK_THAT(error_of([&] { make_plan(base, {{"delay", {-0.1}}}, 1); }), Contains("delay: value -0.1 is invalid"));
  CHECK_THAT(error_of([&] { make_plan(base, {{"kp", {0}}}, 1); }), Contains("kp: value 0 is invalid") &&
                                                                         Contains("drones[0].gains.kp"));
  CHECK_THAT(error_of([&] { make_plan(base, {{"jitter.sigma", {0.01}}}, 1); }), Contains("jitter.sigma"));
  CHECK_THAT(error_of([&] { make_plan(base, {{"seed", {1}}}, 1); }), Contains("use --seeds"));
  CHECK_THAT(error_of([&] { make_plan(base, {}, 0); }), Contains("--seeds: must be >= 1"));
  Scenario high = base;
  high.seed = std::uint64_t(std::numeric_limits<std::int64_t>::max()) - 1;
  CHECK_NOTHROW(make_plan(high, {}, 2));
  CHECK_THAT(error_of([&] { make_plan(high, {}, 3); }), Contains("exceed 2^63 - 1"));
}

SCENARIO("a plan makes its runs when asked and holds at most kMaxRuns of them", "[sweep]") {
  Scenario base = sweep_test::short_tcp_crossing(1.0);
  base.seed = 7;
  GIVEN("a million seeds: the plan holds the base scenario, not a copy per run") {
    const SweepPlan plan = make_plan(base, {{"delay", {0.1}}}, int(kMaxRuns));
    REQUIRE(plan.runs.size() == kMaxRuns);
    const RunSpec last = plan.runs[kMaxRuns - 1];
    CHECK(last.seed == 7 + kMaxRuns - 1);
    CHECK(last.scenario.seed == last.seed);
    CHECK(last.scenario.links.default_link.delay_s == 0.1);
    CHECK_THROWS_AS(plan.runs.at(kMaxRuns), std::out_of_range);
  }
  GIVEN("more runs than kMaxRuns (seeds 10^8; a grid of 10^3 x 10^3 points x 2 seeds)") {
    CHECK_THAT(error_of([&] { make_plan(base, {}, 100'000'000); }),
               Contains("--seeds: 100000000 runs") && Contains("1000000"));
    Axis a{"delay", {}}, b{"loss", {}};
    for (int i = 0; i < 1000; ++i) a.values.push_back(0.001 * i), b.values.push_back(0.0005 * i);
    CHECK_THAT(error_of([&] { make_plan(base, {a, b}, 2); }), Contains("--grid/--seeds: 2000000 runs"));
  }
}
