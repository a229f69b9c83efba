// The summary `swarm run` prints reads the verdict: its first lines say what is not ok (the three
// broken runs of tests/support/broken_runs.hpp, and one recorded in part), a point mass prints no
// tilt or thrust, the links line says the jitter.
#include <catch2/catch.hpp>

#include <sstream>

#include "broken_runs.hpp"
#include "swarmsim/sim/results.hpp"
#include "swarmsim/sim/verdict.hpp"

using namespace swarmsim;
using swarmsim::test::Broken;
using nlohmann::json;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace {
std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}
}  // namespace

TEST_CASE("summary: the first lines are the verdict and what is not ok", "[sim][summary]") {
  SECTION("non-finite") {
    const Scenario s = test::broken_scenario(Broken::non_finite);
    const auto l = lines(sim::format_summary(test::broken_metrics(Broken::non_finite), s));
    CHECK(l.at(0) == "verdict: unphysical (NOT safe)");
    CHECK_THAT(l.at(1), Contains("states that left physics") && Contains("non_finite_state 2"));
    const std::string text = sim::format_summary(test::broken_metrics(Broken::non_finite), s);
    CHECK_THAT(text, Contains("physics: LEFT PHYSICS"));
    CHECK_THAT(text, Contains("non-finite m") && !Contains("nan"));  // the final error: not a number
  }
  SECTION("flipped") {
    const Scenario s = test::broken_scenario(Broken::flipped);
    const auto l = lines(sim::format_summary(test::broken_metrics(Broken::flipped), s));
    CHECK(l.at(0) == "verdict: unphysical (NOT safe)");
    CHECK_THAT(l.at(1), Contains("states that left physics") && Contains("flip"));
  }
  SECTION("agent lost") {
    const Scenario s = test::broken_scenario(Broken::agent_lost);
    const json m = test::broken_metrics(Broken::agent_lost);
    const auto l = lines(sim::format_summary(m, s));
    CHECK(l.at(0) == "verdict: incomplete (NOT safe)");
    CHECK_THAT(l.at(1), StartsWith("  agent 2 lost at t = ") && Contains("s (tick "));
  }
}

TEST_CASE("summary: a run recorded in part says so, and that its figures cover that span", "[sim][summary]") {
  const Scenario s = test::broken_scenario(Broken::agent_lost);
  json m = test::broken_metrics(Broken::agent_lost);
  m["ticks"] = 65;  // as if only the first 65 ticks had been recorded
  m["failure"] = "no progress at tick 65";
  sim::add_verdict(m, s);
  const std::string text = sim::format_summary(m, s);
  const auto l = lines(text);
  CHECK(l.at(0) == "verdict: failed (NOT safe)");
  CHECK(l.at(1) == "  failed: no progress at tick 65");
  CHECK(l.at(2) == "  recorded 65 of 6000 ticks (0.325 s of 30.000 s)");
  CHECK_THAT(text, Contains("0.325 s sim recorded of 30.000 s"));
  CHECK_THAT(text, Contains("the figures below are over the recorded 0.325 s of 30.000 s only"));
}

TEST_CASE("summary: a point mass has no tilt or thrust columns, a 1D one only its x axis", "[sim][summary]") {
  Scenario s = load_scenario_file(SWARMSIM_SOURCE_DIR "/scenarios/thesis/ch3-single-1d-clf.yaml");
  s.duration_s = 0.5;
  const std::string text = sim::format_summary(sim::run_inproc(s).metrics, s);
  CHECK_THAT(text, !Contains("max tilt") && !Contains("thrust [N]") && !Contains("deg "));
  for (const auto& l : lines(text))
    if (l.rfind("drone  rms", 0) == 0) CHECK(l == "drone  rms(4.15)       x | first reach       x | final |p_e|");
  const Scenario q = load_scenario_file(SWARMSIM_SOURCE_DIR "/scenarios/thesis/crossing-k5-0.5.yaml");
  CHECK_THAT(sim::format_summary(sim::run_inproc(q).metrics, q), Contains("max tilt  thrust [N]"));
}

TEST_CASE("summary: the links line says the jitter", "[sim][summary]") {
  Scenario s = test::broken_scenario(Broken::non_finite);
  CHECK_THAT(sim::links_summary(s), Contains("jitter none"));
  s.links.default_link.jitter.dist = netem::JitterDist::normal;
  s.links.default_link.jitter.sigma_s = 0.002;
  CHECK_THAT(sim::links_summary(s), Contains("jitter normal sigma 0.002 s"));
}
