// Expectations checked against a run's metrics (its verdict) and links: each check passes exactly when
// its figure is within its bound; a figure the results lack or that is not finite fails and says so.
#include <cstdio>
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <map>

#include "broken_runs.hpp"
#include "swarmsim/scenario/load.hpp"
#include "swarmsim/sim/expect_check.hpp"
#include "swarmsim/sim/inproc.hpp"
#include "swarmsim/sim/sanity.hpp"
#include "swarmsim/sim/verdict.hpp"

using namespace swarmsim;
using nlohmann::json;
using Catch::Matchers::Contains;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A scenario of flying drones 1, 2 and 3 (none virtual) with expectations `e`.
Scenario three(const Expectations& e) {
  Scenario s;
  for (DroneId id : {1, 2, 3}) {
    DroneSpec d;
    d.id = id;
    s.drones.push_back(d);
  }
  s.expect = e;
  return s;
}

// A whole run's verdict with these counts.
json verdict(const std::string& status = "ok", bool whole = true) {
  sim::RunVerdict v;
  v.status = status;
  v.whole = whole;
  v.ticks_planned = 200;
  v.ticks_recorded = whole ? 200 : 65;
  v.recorded_s = v.ticks_recorded * 0.005;
  if (!whole) {
    v.lost.push_back({"agent", 3, 0.325, 65, "deadline"});
    v.reasons.push_back("agent 3 lost at t = 0.325 s (deadline)");
  }
  return sim::to_json(v);
}

// Metrics and links as docs/RESULTS.md describes them, with round numbers.
json metrics(double min_d, int collisions) {
  json m;
  m["min_distance"] = {{"value", min_d}, {"pair", {1, 2}}, {"t", 0.5}};
  m["min_distance_per_pair"] = json::array({{{"pair", {1, 2}}, {"value", min_d}, {"t", 0.5}},
                                            {{"pair", {1, 3}}, {"value", 1.0}, {"t", 0.0}},
                                            {{"pair", {2, 3}}, {"value", 1.0}, {"t", 0.0}}});
  m["collisions"] = json::array();
  for (int i = 0; i < collisions; ++i) m["collisions"].push_back({{"pair", {1, 2}}, {"t", 0.4}});
  const auto drone = [](DroneId id, double final_error, double thrust_max) {
    return json{{"id", id},
                {"final_position_error", final_error},
                {"first_reach_time", {{"x", 1.0}, {"y", nullptr}, {"z", 2.0}}},
                {"rms_modified", {{"x", 0.01}, {"y", 0.0}, {"z", 0.02}}},
                {"max_tilt_deg", 10.0 * id},
                {"thrust_range_N", {0.5, thrust_max}}};
  };
  m["drones"] = json::array({drone(1, 0.002, 0.7), drone(2, 0.02, 0.8), drone(3, 0.001, 0.9)});
  m["sanity"] = {{"events", json::array()}, {"counts", {{"flip", 0}, {"non_finite_state", 0}}}};
  m["verdict"] = verdict(collisions > 0 ? "collided" : "ok");
  m["verdict"]["collisions"] = collisions;
  return m;
}
// Every directed link of drones 1, 2, 3.
json links() {
  json l = json::array();
  for (DroneId a : {1, 2, 3})
    for (DroneId b : {1, 2, 3})
      if (a != b)
        l.push_back({{"from", a}, {"to", b}, {"sent", 100}, {"delivered", a == 1 && b == 2 ? 90 : 100},
                     {"lost", a == 1 && b == 2 ? 10 : 0}, {"longest_outage_s", a == 1 && b == 2 ? 2.0 : 0.0},
                     {"latency_s", {{"max", a == 1 && b == 2 ? 0.25 : 0.0}}},
                     {"reads", {{"total", 100}, {"no_data", 0}}}, {"age_used_s", {{"max", 0.01}}}});
  return l;
}
std::vector<sim::ExpectCheck> checks(const Expectations& e, const json& m, const json& l = links()) {
  return sim::check_expectations(three(e), m, sim::LinksJson(l));
}
std::vector<bool> oks(const Expectations& e, const json& m, const json& l = links()) {
  std::vector<bool> v;
  for (const auto& c : checks(e, m, l)) v.push_back(c.ok);
  return v;
}
// The checks' outcomes on metrics as written to metrics.json and read back (NaN -> null).
std::vector<bool> oks_written(const Expectations& e, const json& m) { return oks(e, json::parse(m.dump())); }

}  // namespace

TEST_CASE("each expectation passes exactly when its figure is within its bound", "[sim]") {
  Expectations e;
  e.collision = false;
  e.min_distance_at_least_m = 0.3;
  CHECK(oks(e, metrics(0.3, 0)) == std::vector<bool>{true, true, true});   // whole (implied); at the bound: at least holds
  CHECK(oks(e, metrics(0.29, 1)) == std::vector<bool>{true, false, false});
  e = {};
  e.collision = true;
  CHECK(oks(e, metrics(0.1, 1)) == std::vector<bool>{true, true});
  CHECK(oks(e, metrics(0.3, 0)) == std::vector<bool>{true, false});

  e = {};
  e.status = {"ok"};  // no implied whole check: the status says it
  e.pairs = {{3, 1, 1.0}, {2, 1, 0.5}, {2, 3, 1.5}};  // either order
  CHECK(oks(e, metrics(0.4, 0)) == std::vector<bool>{true, true, false, false});

  e = {};
  e.status = {"ok"};
  e.every_drone.final_position_error_below_m = 0.02;  // drone 2's 0.02 is not below it
  CHECK(oks(e, metrics(1, 0)) == std::vector<bool>{true, false});
  e.every_drone.final_position_error_below_m = 0.021;
  CHECK(oks(e, metrics(1, 0)) == std::vector<bool>{true, true});
}

TEST_CASE("a failed check prints its bound and figure in digits that tell them apart", "[sim]") {
  // 0.275726 and the nearest doubles either side print alike in 6 significant digits; each must read
  // back as itself.
  const double bound = 0.275726, got = std::nextafter(bound, 0.0);
  Expectations e;
  e.min_distance_at_least_m = bound;
  const auto c = checks(e, metrics(got, 0));
  REQUIRE(c.size() == 2);
  CHECK_FALSE(c[1].ok);
  CHECK(c[1].expected == ">= 0.275726 m");
  CHECK(std::stod(c[1].actual) == got);  // the text up to " m" reads back as the figure, exactly
  CHECK(c[1].actual.rfind("0.275726 ", 0) != 0);
}

TEST_CASE("final_position_error_below holds only if every flying drone has a final error below it", "[sim]") {
  Expectations e;
  e.every_drone.final_position_error_below_m = 0.05;
  e.status = {"ok"};
  json m = metrics(1, 0);
  REQUIRE(oks(e, m) == std::vector<bool>{true, true});
  SECTION("a drone without one") {
    m["drones"][1].erase("final_position_error");
    const auto c = checks(e, m);
    CHECK_FALSE(c[1].ok);
    CHECK_THAT(c[1].actual, Contains("drone 2: none"));
  }
  SECTION("a drone missing from the metrics") {
    m["drones"].erase(1);
    CHECK(oks(e, m) == std::vector<bool>{true, false});
  }
  SECTION("a NaN final error: fails in memory and as written (null)") {
    m["drones"][1]["final_position_error"] = kNaN;
    CHECK(oks(e, m) == std::vector<bool>{true, false});
    CHECK(oks_written(e, m) == std::vector<bool>{true, false});
    m["drones"][1]["final_position_error"] = std::numeric_limits<double>::infinity();
    CHECK(oks(e, m) == std::vector<bool>{true, false});
  }
  SECTION("every drone without one") {
    for (auto& d : m["drones"]) d["final_position_error"] = nullptr;
    CHECK(oks(e, m) == std::vector<bool>{true, false});
  }
}

TEST_CASE("distance bounds fail once a drone's state went non-finite", "[sim]") {
  Expectations e;
  e.collision = false;
  e.min_distance_at_least_m = 0.3;
  e.pairs = {{1, 3, 0.5}, {2, 3, 0.5}};
  e.status = {"unphysical"};
  json m = metrics(0.5, 0);
  m["verdict"]["status"] = "unphysical";
  REQUIRE(oks(e, m) == std::vector<bool>{true, true, true, true, true});
  // Drone 2 went NaN at t = 0.3: its distances from then on were never below 2 r (NaN < x is false),
  // so no collision was counted and the minima are of the ticks before.
  m["sanity"]["events"].push_back({{"event", "non_finite_state"}, {"id", 2}, {"t", 0.3}, {"ticks", 140}});
  m["sanity"]["counts"]["non_finite_state"] = 1;
  const auto c = checks(e, m);
  CHECK(oks(e, m) == std::vector<bool>{true, false, false, true, false});
  CHECK_THAT(c[1].actual, Contains("drone 2 had a non-finite state"));
  CHECK(oks_written(e, m) == std::vector<bool>{true, false, false, true, false});
  // No finite distance at all: null in metrics.json.
  m["min_distance"] = nullptr;
  CHECK_THAT(checks(e, m)[2].actual, Contains("no finite distance"));
}

TEST_CASE("a run that is not whole fails unless the section says otherwise", "[sim]") {
  json m = metrics(1, 0);
  m["verdict"] = verdict("incomplete", false);
  Expectations e;
  e.collision = false;
  auto c = checks(e, m);
  REQUIRE(c.size() == 2);
  CHECK((c[0].name == "whole" && !c[0].ok && c[1].ok));
  CHECK_THAT(c[0].actual, Contains("agent 3 lost at t = 0.325 s"));
  e.whole = false;
  CHECK(oks(e, m) == std::vector<bool>{true, true});
  c = checks(e, m);
  CHECK_THAT(c[0].actual, Contains("65 of 200 ticks recorded"));
  e.whole.reset();
  e.status = {"incomplete", "failed"};
  CHECK(oks(e, m) == std::vector<bool>{true, true});
  e.status = {"ok"};
  CHECK(oks(e, m) == std::vector<bool>{false, true});
  // Without a verdict nothing can be said: one failed check naming it.
  m.erase("verdict");
  c = checks(e, m);
  REQUIRE(c.size() == 1);
  CHECK((c[0].name == "verdict" && !c[0].ok));
}

TEST_CASE("per-drone bounds: first reach and RMS (4.15) per axis, max tilt, thrust range, for all or one", "[sim]") {
  const json m = metrics(1, 0);  // tilt 10, 20, 30 deg; thrust [0.5, 0.7], [0.5, 0.8], [0.5, 0.9] N
  Expectations e;
  e.whole = true;
  e.every_drone.first_reach_at_most_s = {1.0, std::nullopt, 2.0};
  CHECK(oks(e, m) == std::vector<bool>{true, true, true});
  e.every_drone.first_reach_at_most_s = {0.99, 10.0, std::nullopt};  // y was never reached: null
  auto c = checks(e, m);
  CHECK(oks(e, m) == std::vector<bool>{true, false, false});
  CHECK((c[1].name == "first_reach_at_most.x" && c[2].name == "first_reach_at_most.y"));
  CHECK_THAT(c[2].actual, Contains("drone 1: none"));

  e = {};
  e.whole = true;
  e.every_drone.rms_modified_at_most_m = {0.01, 0.0, 0.019};
  CHECK(oks(e, m) == std::vector<bool>{true, true, true, false});
  e.every_drone = {};
  e.every_drone.max_tilt_at_most_deg = 30.0;
  CHECK(oks(e, m) == std::vector<bool>{true, true});
  e.every_drone.max_tilt_at_most_deg = 29.0;
  c = checks(e, m);
  CHECK((!c[1].ok && c[1].actual == "drone 3: 30 deg"));
  e.every_drone = {};
  e.every_drone.thrust_within_N = std::array<double, 2>{0.5, 0.9};
  c = checks(e, m);
  CHECK((c[1].ok && c[1].actual == "[0.5, 0.9] N"));
  e.every_drone.thrust_within_N = std::array<double, 2>{0.5, 0.85};
  CHECK(oks(e, m) == std::vector<bool>{true, false});

  // One drone: only its figures count.
  e.every_drone = {};
  DroneExpect one;
  one.id = 1;
  one.max_tilt_at_most_deg = 10.0;
  one.thrust_within_N = std::array<double, 2>{0.4, 0.7};
  e.drones = {one};
  c = checks(e, m);
  CHECK(oks(e, m) == std::vector<bool>{true, true, true});
  CHECK(c[1].name == "drones[0].max_tilt_at_most");
  e.drones[0].id = 2;
  CHECK(oks(e, m) == std::vector<bool>{true, false, false});
}

TEST_CASE("sanity counts: the verdict's sums and each kind", "[sim]") {
  json m = metrics(1, 0);
  m["verdict"]["left_physics"] = 2;
  m["verdict"]["beyond_actuator_limits"] = 5;
  m["sanity"]["counts"]["flip"] = 2;
  Expectations e;
  e.status = {"ok"};
  e.sanity_at_most = {{"left_physics", 2}, {"beyond_actuator_limits", 4}, {"flip", 1}, {"ground_strike", 0}};
  const auto c = checks(e, m);
  REQUIRE(c.size() == 5);
  // std::map order: beyond_actuator_limits, flip, ground_strike (not in these counts), left_physics.
  CHECK((c[1].name == "sanity_at_most.beyond_actuator_limits" && !c[1].ok && c[1].actual == "5 episodes"));
  CHECK((c[2].name == "sanity_at_most.flip" && !c[2].ok));
  CHECK((c[3].name == "sanity_at_most.ground_strike" && !c[3].ok && c[3].actual == "no such count in metrics.json"));
  CHECK((c[4].name == "sanity_at_most.left_physics" && c[4].ok));
}

TEST_CASE("the names an expectation may use are the verdict's and the sanity monitor's", "[sim]") {
  std::vector<std::string> a = verdict_status_names(), b = sim::run_status_values();
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  CHECK(a == b);
  const auto& names = sanity_count_names();
  const auto has = [&](const std::string& n) { return std::find(names.begin(), names.end(), n) != names.end(); };
  for (std::size_t k = 0; k < sim::kSanityKinds; ++k) CHECK(has(sim::to_string(static_cast<sim::Sanity>(k))));
  for (const std::string& k : sim::left_physics_kinds()) CHECK(has(k));
}

TEST_CASE("link expectations: one link or every link, any figure of links.json or a ratio", "[sim]") {
  const auto one = [](bool every, DroneId from, DroneId to, std::string stat, std::optional<double> lo,
                      std::optional<double> hi) {
    Expectations e;
    e.status = {"ok"};
    e.links.push_back({every, from, to, std::move(stat), lo, hi});
    return e;
  };
  const json m = metrics(1, 0);
  const auto ok = [&](const Expectations& e, const json& l = links()) { return checks(e, m, l).back().ok; };
  CHECK(ok(one(false, 1, 2, "longest_outage_s", std::nullopt, 2.0)));
  CHECK_FALSE(ok(one(false, 1, 2, "longest_outage_s", std::nullopt, 1.9)));
  CHECK(ok(one(false, 1, 2, "delivered_fraction", 0.9, std::nullopt)));   // 90 / 100
  CHECK_FALSE(ok(one(false, 1, 2, "lost_fraction", std::nullopt, 0.09)));  // 10 / 100
  CHECK(ok(one(true, 0, 0, "latency_s.max", std::nullopt, 0.25)));
  CHECK_FALSE(ok(one(true, 0, 0, "delivered_fraction", 0.95, std::nullopt)));  // 1 -> 2
  const auto absent = checks(one(false, 1, 2, "reads.fresh", 0.0, std::nullopt), m, links());
  CHECK_FALSE(absent.back().ok);  // the figure is not in this links.json: fails, never passes silently

  SECTION("an empty statistic fails its bound") {
    json l = links();
    l[0]["delivered"] = 0;  // 1 -> 2 delivered nothing: its latencies are 0 by convention, not measured
    l[0]["latency_s"]["max"] = 0.0;
    const auto c = checks(one(true, 0, 0, "latency_s.max", std::nullopt, 0.25), m, l);
    CHECK_FALSE(c.back().ok);
    CHECK_THAT(c.back().actual, Contains("1 -> 2: empty (nothing delivered)"));
    CHECK_FALSE(ok(one(false, 1, 2, "latency_s.max", std::nullopt, 1.0), l));
    l[0]["sent"] = 0;
    CHECK_FALSE(ok(one(false, 1, 2, "lost_fraction", std::nullopt, 1.0), l));
    l[0]["reads"]["no_data"] = 100;  // never read from a sample
    CHECK_FALSE(ok(one(false, 1, 2, "age_used_s.max", std::nullopt, 1.0), l));
  }
  SECTION("every directed link between the flying drones must be in links.json") {
    // Agent 3 lost mid-run (real time): its incoming links 1 -> 3 and 2 -> 3 were never reported.
    json l = json::array();
    for (const json& x : links())
      if (x["to"] != 3) l.push_back(x);
    const auto c = checks(one(true, 0, 0, "sent", 0.0, std::nullopt), m, l);
    CHECK_FALSE(c.back().ok);
    CHECK_THAT(c.back().actual, Contains("2 of 6 links missing from links.json (first: 1 -> 3)"));
    CHECK_FALSE(ok(one(false, 2, 3, "sent", 0.0, std::nullopt), l));
    CHECK(checks(one(false, 2, 3, "sent", 0.0, std::nullopt), m, l).back().actual == "no such link in links.json");
  }
}

TEST_CASE("every figure an expectation may name is in the links.json of a real run", "[sim]") {
  Scenario s = load_scenario_file(std::string(SWARMSIM_SOURCE_DIR) + "/scenarios/stress/crossing-tcp-k5-0.5.yaml");
  s.duration_s = 0.5;
  const sim::RunOutput out = sim::run_inproc(s);
  REQUIRE(out.links.json().size() == 2);
  for (const std::string& stat : link_stat_names()) {
    INFO(stat);
    s.expect = {};
    s.expect.links.push_back({true, 0, 0, stat, -1e300, std::nullopt});  // any finite value passes
    const auto c = sim::check_expectations(s, out.metrics, out.links);
    CHECK(c.size() == 2);  // whole (implied) and the link
    CHECK(std::all_of(c.begin(), c.end(), [](const sim::ExpectCheck& k) { return k.ok; }));
  }
}

TEST_CASE("expect on the three broken runs: lost agent, non-finite, flipped", "[sim][consumer]") {
  using test::Broken;
  // What a CI job would gate on: no collision, a clearance, every drone settled.
  Expectations e;
  e.collision = false;
  e.min_distance_at_least_m = 0.3;
  e.every_drone.final_position_error_below_m = 0.05;
  const auto run = [&](Broken b, const Expectations& x) {
    Scenario s = test::broken_scenario(b);
    s.expect = x;
    const json m = test::broken_metrics(b);
    const json links = b == Broken::agent_lost
                           ? json::parse(test::read_text(test::agent_lost_dir() / "links.json"))
                           : json(sim::run_inproc(s).links.json());
    std::map<std::string, sim::ExpectCheck> by_name;
    for (const auto& c : sim::check_expectations(s, m, sim::LinksJson(links))) by_name[c.name] = c;
    return by_name;
  };
  SECTION("agent lost: the run is not whole, so it fails, naming the loss; its drone fell once its motors went off") {
    const auto c = run(Broken::agent_lost, e);
    REQUIRE(c.size() == 4);
    CHECK((c.at("collision").ok && c.at("min_distance_at_least").ok));
    // The recorded run's own verdict: agent 2 lost, then its drone's ground strike (the plant's motors-off policy).
    const json lost = test::broken_metrics(Broken::agent_lost)["verdict"]["lost"].at(0);
    REQUIRE(lost["id"] == 2);
    CHECK_FALSE(c.at("final_position_error_below").ok);
    CHECK_FALSE(c.at("whole").ok);
    char at[64];
    std::snprintf(at, sizeof at, "agent 2 lost at t = %.3f s", lost["t"].get<double>());
    CHECK_THAT(c.at("whole").actual, Contains(at));
  }
  SECTION("non-finite: whole, but no distance and no final error is a number") {
    const auto c = run(Broken::non_finite, e);
    REQUIRE(c.size() == 4);
    CHECK(c.at("whole").ok);
    CHECK_FALSE(c.at("collision").ok);
    CHECK_FALSE(c.at("min_distance_at_least").ok);
    CHECK_FALSE(c.at("final_position_error_below").ok);
    CHECK_THAT(c.at("collision").actual, Contains("had a non-finite state"));
  }
  SECTION("flipped: the states that left physics are counted and the status says so") {
    Expectations x;
    x.sanity_at_most = {{"left_physics", 0}};
    x.status = {"ok", "collided"};
    const json m = test::broken_metrics(Broken::flipped);
    std::int64_t left = 0;  // counted from the episodes themselves
    for (const json& ev : m["sanity"]["events"])
      for (const std::string& k : sim::left_physics_kinds()) left += ev["event"] == k;
    REQUIRE(left > 0);
    const auto c = run(Broken::flipped, x);
    REQUIRE(c.size() == 2);
    CHECK_FALSE(c.at("sanity_at_most.left_physics").ok);
    CHECK(c.at("sanity_at_most.left_physics").actual == std::to_string(left) + " episodes");
    CHECK_FALSE(c.at("status").ok);
    CHECK_THAT(c.at("status").actual, Contains("unphysical"));
  }
}
