// The run verdict (docs/RESULTS.md, the verdict): the status precedence on metrics built by hand, and
// what the three broken runs of tests/support/broken_runs.hpp (non-finite, flipped, agent lost) are
// judged; the thesis crossing demands beyond actuator limits without leaving physics.
#include <catch2/catch.hpp>

#include "broken_runs.hpp"
#include "swarmsim/sim/verdict.hpp"

using namespace swarmsim;
using namespace swarmsim::sim;
using swarmsim::test::Broken;
using nlohmann::json;
using Catch::Matchers::Contains;

namespace {

// A whole 10-tick inproc run with nothing wrong; the cases below break one thing each.
json clean() {
  json m;
  m["ticks"] = 10;
  m["collisions"] = json::array();
  m["sanity"] = {{"events", json::array()}, {"counts", json::object()}};
  return m;
}
RunVerdict judge(const json& m) { return judge_run(m, 10, 0.005); }

bool any_contains(const std::vector<std::string>& lines, const std::string& text) {
  for (const auto& l : lines)
    if (l.find(text) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST_CASE("verdict: status precedence failed > incomplete > unphysical > collided > ok", "[sim][verdict]") {
  json m = clean();
  RunVerdict v = judge(m);
  CHECK(v.status == "ok");
  CHECK(v.whole);
  CHECK(v.recorded_s == 10 * 0.005);
  CHECK(v.reasons.empty());
  CHECK(safe(v));
  CHECK_FALSE(v.realtime.has_value());

  m["sanity"]["counts"]["beyond_actuator_limits"] = 2;  // reported, not unsafe
  m["sanity"]["counts"]["ground_contact"] = 1;
  v = judge(m);
  CHECK(v.status == "ok");
  CHECK(v.beyond_actuator_limits == 2);
  CHECK(v.left_physics == 0);
  CHECK(safe(v));

  m["collisions"].push_back({{"pair", {1, 2}}, {"t", 0.01}});
  CHECK(judge(m).status == "collided");
  CHECK_FALSE(safe(judge(m)));
  m["sanity"]["counts"]["flip"] = 1;
  m["sanity"]["counts"]["left_arena"] = 2;
  v = judge(m);
  CHECK(v.status == "unphysical");
  CHECK(v.left_physics == 3);
  CHECK(any_contains(v.reasons, "3 episode(s) of states that left physics: flip 1, left_arena 2"));
  m["ticks"] = 7;
  v = judge(m);
  CHECK(v.status == "incomplete");
  CHECK_FALSE(v.whole);
  CHECK(v.reasons.at(0) == "recorded 7 of 10 ticks (0.035 s of 0.050 s)");
  m["failure"] = "the plant died";
  v = judge(m);
  CHECK(v.status == "failed");
  CHECK(v.reasons.at(0) == "failed: the plant died");
}

TEST_CASE("verdict: lost processes once each, with the earliest detection that says when", "[sim][verdict]") {
  json m = clean();
  m["events"] = json::array(
      {{{"event", "process_died"}, {"process", "swarm-agent 3"}},
       {{"event", "neighbour_lost"}, {"id", 3}, {"tick", 5}, {"t", 0.025}, {"detected_by", "liveliness"}, {"process", "agent 1"}},
       {{"event", "agent_lost"}, {"id", 3}, {"tick", 4}, {"t", 0.02}, {"detected_by", "deadline"}, {"process", "plant 0"}},
       {{"event", "process_died"}, {"process", "swarm-agent 1"}, {"lost", false}}});  // exit 5: lost a peer
  RunVerdict v = judge(m);
  REQUIRE(v.lost.size() == 1);
  CHECK(v.lost[0].who == "agent");
  CHECK(v.lost[0].id == 3);
  CHECK(v.lost[0].t == 0.02);
  CHECK(v.lost[0].detected_by == "deadline");
  CHECK(v.status == "incomplete");
  CHECK(any_contains(v.reasons, "agent 3 lost at t = 0.020 s (tick 4) (deadline)"));
  m["events"].push_back({{"event", "plant_lost"}, {"id", 0}, {"detected_by", "liveliness"}, {"process", "agent 2"}});
  CHECK(judge(m).status == "failed");  // the plant lost: the run cannot be whole
}

TEST_CASE("verdict: real time without the plant's report is unknown, never 0 % misses", "[sim][verdict]") {
  json m = clean();
  m["time_mode"] = "realtime";
  m["realtime"] = {{"plant", nullptr}, {"command_deadline_miss_fraction", nullptr}, {"reports_missing", {"plant"}}};
  RunVerdict v = judge(m);
  CHECK(v.realtime == "unknown");
  REQUIRE(v.lost.size() == 1);
  CHECK(v.lost[0].who == "plant");
  CHECK(v.lost[0].detected_by == "report_missing");
  CHECK(any_contains(v.reasons, "real time: unknown"));
  m["realtime"] = {{"plant", json::object()}, {"command_deadline_miss_fraction", 0.02}};
  CHECK(judge(m).realtime == "not_held");
  m["realtime"]["command_deadline_miss_fraction"] = 0.0099;
  CHECK(judge(m).realtime == "held");
}

TEST_CASE("verdict: to_json and verdict_from_json agree; a missing key is named", "[sim][verdict]") {
  json m = clean();
  m["ticks"] = 3;
  m["events"] = json::array({{{"event", "agent_lost"}, {"id", 2}, {"tick", 1}, {"t", 0.005}, {"detected_by", "deadline"}}});
  json metrics;
  metrics["verdict"] = to_json(judge(m));
  CHECK(to_json(verdict_from_json(metrics)) == metrics["verdict"]);
  metrics["verdict"].erase("left_physics");
  CHECK_THROWS_WITH(verdict_from_json(metrics), Contains("verdict.left_physics"));
  CHECK_THROWS_WITH(verdict_from_json(json::object()), Contains("no \"verdict\""));
  metrics["verdict"] = to_json(judge(m));
  metrics["verdict"]["status"] = "complete";  // the old run_status
  CHECK_THROWS_WITH(verdict_from_json(metrics), Contains("verdict.status 'complete'"));
}

TEST_CASE("verdict: the three broken runs", "[sim][verdict]") {
  SECTION("non-finite: unphysical, whole, its non-finite episodes counted as left physics") {
    const json m = test::broken_metrics(Broken::non_finite);
    const RunVerdict v = verdict_from_json(m);
    CHECK(v.status == "unphysical");
    CHECK(v.whole);
    CHECK(m["sanity"]["counts"]["non_finite_state"].get<int>() == 2);  // both drones, from the first tick on
    CHECK(v.left_physics >= 2);
    CHECK_FALSE(safe(v));
  }
  SECTION("flipped: unphysical, flips counted as left physics") {
    const json m = test::broken_metrics(Broken::flipped);
    const RunVerdict v = verdict_from_json(m);
    CHECK(v.status == "unphysical");
    CHECK(m["sanity"]["counts"]["flip"].get<int>() > 0);
    CHECK(v.left_physics >= m["sanity"]["counts"]["flip"].get<int>());
    CHECK_FALSE(safe(v));
  }
  SECTION("agent lost: incomplete, agent 2 lost (the plant's Command deadline), every tick recorded") {
    const json m = test::broken_metrics(Broken::agent_lost);
    const RunVerdict v = verdict_from_json(m);
    CHECK(v.status == "incomplete");
    CHECK_FALSE(v.whole);
    CHECK(v.ticks_recorded == v.ticks_planned);
    CHECK(v.ticks_planned == 6000);  // 30 s at 200 Hz
    REQUIRE(v.lost.size() == 1);
    CHECK(v.lost[0].who == "agent");
    CHECK(v.lost[0].id == 2);
    CHECK(v.lost[0].t.has_value());
    CHECK(v.lost[0].detected_by == "deadline");
    CHECK_FALSE(safe(v));
    // The verdict recorded equals the one judged again from the same metrics.
    CHECK(to_json(judge_run(m, v.ticks_planned, 0.005)) == m["verdict"]);
  }
}

TEST_CASE("verdict: the thesis crossing demands beyond actuator limits, leaves no physics", "[sim][verdict]") {
  const Scenario s = load_scenario_file(SWARMSIM_SOURCE_DIR "/scenarios/thesis/crossing-k5-0.5.yaml");
  const json m = run_inproc(s).metrics;
  const RunVerdict v = verdict_from_json(m);
  CHECK(v.left_physics == 0);
  CHECK(v.beyond_actuator_limits > 0);
  double demand = 0.0;
  for (const auto& e : m["sanity"]["events"]) {
    CHECK(e["event"] == "beyond_actuator_limits");
    CHECK(e["limit_N"].get<double>() == 1.3066);  // the Mambo's f_max (docs/MODELS.md)
    demand = std::max(demand, e["max_thrust_N"].get<double>());
  }
  CHECK(demand > 1.3066);
  CHECK(v.status != "unphysical");
}
