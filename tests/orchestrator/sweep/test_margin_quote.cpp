// Margins a paper can quote: brackets that were run, rounding the safe way, every fall of the
// unsafe count, integer keys, runs counted by their verdict, the confirmation and a figure scaled to
// the data. Synthetic RunOnes with known answers.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <regex>
#include <set>

#include "broken_runs.hpp"
#include "sweep_fixtures.hpp"
#include "swarmsim/sweep/grid.hpp"
#include "swarmsim/sweep/margin.hpp"
#include "swarmsim/sweep/margin_report.hpp"
#include "swarmsim/sweep/pool.hpp"

using namespace swarmsim;
using namespace swarmsim::sweep;
using Catch::Matchers::Contains;
using swarmsim::sweep_test::delay_options;

namespace {

RunResult ok_run() {
  RunResult r;
  r.ok = true;
  r.verdict.status = "ok";
  return r;
}

RunResult collided_run() {
  RunResult r = ok_run();
  r.verdict.collisions = 1;
  r.verdict.status = "collided";
  return r;
}

// Every (delay, seed) a batch ran.
struct Seen {
  std::set<std::pair<double, std::uint64_t>> runs;
};

RunBatch recording(const RunOne& run, Seen* seen) {
  return [run, seen](std::size_t n, const ScenarioAt& scenario) {
    std::vector<RunResult> out;
    for (std::size_t i = 0; i < n; ++i) {
      const Scenario s = scenario(i);
      if (seen) seen->runs.insert({s.links.default_link.delay_s, s.seed});
      out.push_back(run_here(s, run));
    }
    return out;
  };
}

Scenario at_delay(const Scenario& base, double d) {
  Scenario s = base;
  s.links.default_link.delay_s = d;
  return s;
}

}  // namespace

TEST_CASE("decimal_down and decimal_up round the value's decimal text towards -inf and +inf", "[sweep]") {
  CHECK(decimal_down(0.046875, 3) == "0.046");
  CHECK(decimal_up(0.046875, 3) == "0.047");
  CHECK(decimal_up(0.047, 3) == "0.047");   // the text 0.047 is what was run: nothing to raise
  CHECK(decimal_down(0.047, 3) == "0.047");
  CHECK(decimal_up(0.0471, 3) == "0.048");
  CHECK(decimal_up(0.0999, 3) == "0.1");
  CHECK(decimal_up(9.9999, 2) == "10");
  CHECK(decimal_down(9.9999, 2) == "9.99");
  CHECK(decimal_down(-0.0471, 3) == "-0.048");
  CHECK(decimal_up(-0.0471, 3) == "-0.047");
  CHECK(decimal_up(-0.0001, 3) == "0");
  CHECK(decimal_down(1e-7, 3) == "0");
  CHECK(decimal_up(1e-7, 3) == "0.001");
  CHECK(decimal_down(5, 0) == "5");
  CHECK(decimal_up(5.5, 0) == "6");
  CHECK(decimal_down(std::nan(""), 2).empty());
}

SCENARIO("a margin's bracket is values that were run, and its rounding stays on the safe side", "[sweep]") {
  const Scenario base = sweep_test::short_tcp_crossing(1.0);
  // Every seed is safe up to 0.0469 s and not from there on: the bisection over [0, 1] (probes 0.25
  // apart, tol 0.005) ends on safe = 0.046875 (= 3/64), which rounded to the nearest 3 decimals is
  // 0.047, a value that is not safe.
  const RunOne run = [](const Scenario& s) { return s.links.default_link.delay_s > 0.0469 ? collided_run() : ok_run(); };
  Seen seen;
  const MarginResult m = find_margin(base, delay_options(0.0, 1.0, 0.005, 3), recording(run, &seen));
  REQUIRE(m.kind == MarginKind::found);
  THEN("both ends were run by every seed, and are the exact values") {
    for (std::uint64_t seed = base.seed; seed < base.seed + 3; ++seed) {
      CHECK(seen.runs.count({m.safe, seed}) == 1);
      CHECK(seen.runs.count({m.unsafe, seed}) == 1);
    }
    CHECK(m.safe == 0.046875);
    CHECK(m.unsafe - m.safe <= 0.005);
  }
  THEN("the rounded safe value is safe and the rounded unsafe value is not, run again") {
    const int d = tol_decimals(0.005);
    const double safe_rounded = std::stod(decimal_down(m.safe, d));
    const double unsafe_rounded = std::stod(decimal_up(m.unsafe, d));
    CHECK(run(at_delay(base, safe_rounded)).safe());
    CHECK_FALSE(run(at_delay(base, unsafe_rounded)).safe());
    CHECK(safe_rounded <= m.safe);
    CHECK(unsafe_rounded >= m.unsafe);
  }
  THEN("margin.json and margin.csv hold the exact values beside the rounded ones") {
    MarginReport rep;
    rep.scenario = "s";
    rep.options = delay_options(0.0, 1.0, 0.005, 3);
    rep.points.push_back({{}, m});
    const nlohmann::json j = margin_json(rep);
    CHECK(j["points"][0]["safe"].get<double>() == m.safe);
    CHECK(j["points"][0]["unsafe"].get<double>() == m.unsafe);
    CHECK(j["points"][0]["safe_rounded_down"].get<double>() == 0.046);
    const std::string csv = margin_csv(rep);
    CHECK_THAT(csv, Contains(",found,0.046875," + number_text(m.unsafe) + ",0.046,"));
  }
}

SCENARIO("every fall of the unsafe count as the value grows is reported, also between probes", "[sweep]") {
  const Scenario base = sweep_test::short_tcp_crossing(1.0);  // seeds 1, 2
  // Seed 1 is not safe from 0.3 on; seed 2 only on [0.35, 0.4) and from 0.8 on. With no probes,
  // seed 1's bisection runs 0.375 and 0.5, where seed 2's own never looks: there the count of unsafe
  // seeds goes 2 -> 1 as the delay grows.
  const RunOne run = [](const Scenario& s) {
    const double d = s.links.default_link.delay_s;
    const bool unsafe = s.seed == 1 ? d >= 0.3 : (d >= 0.35 && d < 0.4) || d >= 0.8;
    return unsafe ? collided_run() : ok_run();
  };
  MarginOptions o = delay_options(0.0, 1.0, 0.01, 2);
  o.probes = 0;
  const MarginResult m = find_margin(base, o, recording(run, nullptr));
  THEN("the table has every seed at every value, and the falls at (0.375, 0.5] are listed") {
    for (const ValueCounts& v : m.table) CHECK(v.counts.runs == 2);
    bool count_fall = false, seed_fall = false;
    for (const NonMonotone& n : m.non_monotone) {
      if (n.below == 0.375 && n.above == 0.5 && !n.seed) count_fall = n.unsafe_below == 2 && n.unsafe_above == 1;
      if (n.below == 0.375 && n.above == 0.5 && n.seed == 2u) seed_fall = true;
    }
    CHECK(count_fall);
    CHECK(seed_fall);
  }
  THEN("the margin is seed 1's threshold, bracketed by values both seeds ran") {
    REQUIRE(m.kind == MarginKind::found);
    CHECK((m.safe < 0.3 && 0.3 <= m.unsafe && m.unsafe - m.safe <= 0.01));
    CHECK(m.counts_at(m.safe)->ok == 2);
    CHECK(m.counts_at(m.unsafe)->collided == 1);
  }
}

SCENARIO("a run that is not whole, left physics or went non-finite is never counted safe", "[sweep]") {
  const Scenario base = sweep_test::short_tcp_crossing(1.0);
  struct Case {
    const char* name;
    RunResult (*make)();
    std::int64_t RunCounts::*field;
  };
  const Case cases[] = {
      {"an agent lost (not whole)", [] { RunResult r = ok_run(); r.verdict.whole = false; r.verdict.status = "incomplete"; return r; },
       &RunCounts::incomplete},
      {"a flip (left physics)", [] { RunResult r = ok_run(); r.verdict.left_physics = 1; r.verdict.status = "unphysical"; return r; },
       &RunCounts::unphysical},
      {"non-finite and collided", [] { RunResult r = collided_run(); r.verdict.left_physics = 1; r.verdict.status = "unphysical"; return r; },
       &RunCounts::unphysical},
  };
  for (const Case& c : cases) {
    GIVEN(c.name << " from delay 0.2 on, no collision counted below") {
      const auto make = c.make;
      const RunOne run = [make](const Scenario& s) { return s.links.default_link.delay_s >= 0.2 ? make() : ok_run(); };
      const MarginResult m = find_margin(base, delay_options(0.0, 1.0, 0.01, 2), recording(run, nullptr));
      REQUIRE(m.kind == MarginKind::found);
      CHECK((m.safe < 0.2 && 0.2 <= m.unsafe));
      const RunCounts* at = m.counts_at(m.unsafe);
      REQUIRE(at);
      CHECK(at->*c.field == 2);
      CHECK(at->ok == 0);
    }
  }
  GIVEN("thrust beyond the actuator limits only: counted, and safe") {
    const RunOne run = [](const Scenario& s) {
      RunResult r = ok_run();
      r.verdict.beyond_actuator_limits = s.links.default_link.delay_s >= 0.2 ? 1 : 0;
      return r;
    };
    const MarginResult m = find_margin(base, delay_options(0.0, 1.0, 0.01, 2), recording(run, nullptr));
    CHECK(m.kind == MarginKind::above_hi);
    CHECK(m.counts_at(1.0)->beyond_actuator_limits == 2);
    CHECK(m.counts_at(1.0)->ok == 2);
  }
}

SCENARIO("an integer key is bisected in whole numbers", "[sweep]") {
  const Scenario base = sweep_test::short_tcp_crossing(1.0);
  const RunOne run = [](const Scenario& s) { return s.links.default_link.send_every >= 7 ? collided_run() : ok_run(); };
  MarginOptions o;
  o.key = "send_every";
  o.lo = 1;
  o.hi = 20;
  o.tol = 0.19;  // below 1: the bracket ends on adjacent whole numbers
  o.seeds = 2;
  const MarginResult m = find_margin(base, o, recording(run, nullptr));
  REQUIRE(m.kind == MarginKind::found);
  CHECK(m.safe == 6);
  CHECK(m.unsafe == 7);
  for (const ValueCounts& v : m.table) CHECK(v.value == std::floor(v.value));
  o.lo = 1.5;
  CHECK_THROWS_WITH(find_margin(base, o, recording(run, nullptr)), Contains("send_every takes whole numbers"));
  o.key = "links[1to2].send_every";
  o.lo = 1;
  CHECK_NOTHROW(find_margin(base, o, recording([](const Scenario&) { return ok_run(); }, nullptr)));
}

SCENARIO("the confirmation runs fresh seeds at the safe value", "[sweep]") {
  Scenario base = sweep_test::short_tcp_crossing(1.0);
  base.seed = 100;
  // Not safe from 0.5 on; at any delay, also every seed divisible by 7.
  const RunOne run = [](const Scenario& s) {
    return s.links.default_link.delay_s >= 0.5 || s.seed % 7 == 0 ? collided_run() : ok_run();
  };
  MarginOptions o = delay_options(0.0, 1.0, 0.01, 5);  // seeds 100..104: none divisible by 7
  o.confirm = 200;                                     // seeds 105..304
  const MarginResult m = find_margin(base, o, recording(run, nullptr));
  REQUIRE(m.kind == MarginKind::found);
  REQUIRE(m.confirmation);
  const Confirmation& c = *m.confirmation;
  std::int64_t sevens = 0;
  for (std::uint64_t seed = 105; seed < 305; ++seed) sevens += seed % 7 == 0;
  CHECK(c.value == m.safe);
  CHECK(c.first_seed == 105);
  CHECK(c.counts.runs == 200);
  CHECK(c.counts.collided == sevens);
  CHECK(c.p_unsafe == Approx(double(sevens) / 200.0));
  CHECK((c.wilson95.lo < c.p_unsafe && c.p_unsafe < c.wilson95.hi));
}

SCENARIO("margin.svg spans the data, not the search interval", "[sweep]") {
  MarginReport rep;
  rep.scenario = "s";
  rep.options = delay_options(0.0, 1.0, 0.005, 1);
  rep.axes = {Axis{"k_avoid", {0.5, 1, 2}}};
  const double brackets[3][2] = {{0.040, 0.045}, {0.050, 0.055}, {0.060, 0.0625}};
  for (int i = 0; i < 3; ++i) {
    MarginResult m;
    m.kind = MarginKind::found;
    m.safe = brackets[i][0];
    m.unsafe = brackets[i][1];
    rep.points.push_back({{rep.axes[0].values[std::size_t(i)]}, m});
  }
  const std::string svg = margin_svg(rep);
  const std::regex tick(R"(class="ytick"[^>]*>([-0-9.]+)<)");
  std::vector<double> ticks;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), tick); it != std::sregex_iterator(); ++it)
    ticks.push_back(std::stod((*it)[1]));
  REQUIRE(ticks.size() >= 3);
  const auto [lo, hi] = std::minmax_element(ticks.begin(), ticks.end());
  CHECK(*lo <= 0.040);
  CHECK(*lo >= 0.030);
  CHECK(*hi >= 0.0625);
  CHECK(*hi <= 0.075);
}

SCENARIO("a margin counts the runs that lost an agent, went non-finite or flipped as not safe", "[sweep][verdict]") {
  // The broken runs every consumer's test reads (tests/support/broken_runs.hpp), as the runs from
  // delay 0.2 on; a clean run below.
  const Scenario base = sweep_test::short_tcp_crossing(1.0);
  for (const test::Broken b : {test::Broken::agent_lost, test::Broken::non_finite, test::Broken::flipped}) {
    GIVEN(test::to_string(b)) {
      RunResult broken = result_from_metrics(test::broken_metrics(b));
      broken.ok = true;
      CHECK_FALSE(broken.safe());
      const RunOne run = [broken](const Scenario& x) { return x.links.default_link.delay_s >= 0.2 ? broken : ok_run(); };
      const MarginResult m = find_margin(base, delay_options(0.0, 1.0, 0.01, 2), recording(run, nullptr));
      REQUIRE(m.kind == MarginKind::found);
      CHECK((m.safe < 0.2 && 0.2 <= m.unsafe));
      const RunCounts* at = m.counts_at(m.unsafe);
      REQUIRE(at);
      CHECK(at->ok == 0);
      if (b == test::Broken::agent_lost) CHECK(at->incomplete == 2);
      else CHECK(at->unphysical == 2);
      CHECK(m.counts_at(1.0)->ok == 0);
    }
  }
}
