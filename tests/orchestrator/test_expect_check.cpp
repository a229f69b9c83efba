// Expectations checked against a run's metrics and links: each check passes exactly when its
// figure is within its bound; a figure the results lack fails and says so.
#include <catch2/catch.hpp>

#include "swarmsim/scenario/load.hpp"
#include "swarmsim/sim/expect_check.hpp"
#include "swarmsim/sim/inproc.hpp"

using namespace swarmsim;
using nlohmann::json;
using Catch::Matchers::Contains;

namespace {

// Metrics and links as docs/RESULTS.md describes them, with round numbers.
json metrics(double min_d, int collisions) {
  json m;
  m["min_distance"] = {{"value", min_d}, {"pair", {1, 2}}, {"t", 0.5}};
  m["min_distance_per_pair"] = json::array({{{"pair", {1, 2}}, {"value", min_d}, {"t", 0.5}},
                                            {{"pair", {1, 3}}, {"value", 1.0}, {"t", 0.0}}});
  m["collisions"] = json::array();
  for (int i = 0; i < collisions; ++i) m["collisions"].push_back({{"pair", {1, 2}}, {"t", 0.4}});
  m["drones"] = json::array({{{"id", 1}, {"final_position_error", 0.002}}, {{"id", 2}, {"final_position_error", 0.02}}});
  m["sanity"] = {{"events", json::array()}, {"counts", json::object()}};
  m["verdict"] = {{"status", "ok"}};
  return m;
}
json links() {
  return json::array({{{"from", 1}, {"to", 2}, {"sent", 100}, {"delivered", 90}, {"lost", 10}, {"longest_outage_s", 2.0},
                       {"latency_s", {{"max", 0.25}}}},
                      {{"from", 2}, {"to", 1}, {"sent", 100}, {"delivered", 100}, {"lost", 0}, {"longest_outage_s", 0.0},
                       {"latency_s", {{"max", 0.0}}}}});
}
std::vector<bool> oks(const Expectations& e, const json& m, const json& l = links()) {
  std::vector<bool> v;
  for (const auto& c : sim::check_expectations(e, m, sim::LinksJson(l))) v.push_back(c.ok);
  return v;
}

}  // namespace

TEST_CASE("each expectation passes exactly when its figure is within its bound", "[sim]") {
  Expectations e;
  e.collision = false;
  e.min_distance_at_least_m = 0.3;
  CHECK(oks(e, metrics(0.3, 0)) == std::vector<bool>{true, true});   // at the bound: at least holds
  CHECK(oks(e, metrics(0.29, 1)) == std::vector<bool>{false, false});
  e = {};
  e.collision = true;
  CHECK(oks(e, metrics(0.1, 1)) == std::vector<bool>{true});
  CHECK(oks(e, metrics(0.3, 0)) == std::vector<bool>{false});

  e = {};
  e.pairs = {{3, 1, 1.0}, {2, 1, 0.5}, {2, 3, 0.1}};  // either order; 2-3 is not in the metrics
  CHECK(oks(e, metrics(0.4, 0)) == std::vector<bool>{true, false, false});

  e = {};
  e.final_position_error_below_m = 0.02;  // drone 2's 0.02 is not below it
  CHECK(oks(e, metrics(1, 0)) == std::vector<bool>{false});
  e.final_position_error_below_m = 0.021;
  CHECK(oks(e, metrics(1, 0)) == std::vector<bool>{true});

  e = {};
  e.sane = true;
  e.run_status = "ok";
  json flagged = metrics(1, 0);
  flagged["sanity"]["events"].push_back({{"kind", "flip"}});
  flagged["sanity"]["counts"]["flip"] = 1;
  flagged["verdict"]["status"] = "unphysical";
  CHECK(oks(e, metrics(1, 0)) == std::vector<bool>{true, true});
  const auto c = sim::check_expectations(e, flagged, sim::LinksJson(links()));
  CHECK((!c[0].ok && !c[1].ok));
  CHECK_THAT(c[0].actual, Contains("1 sanity events (flip)"));
  CHECK(c[1].actual == "unphysical");
}

TEST_CASE("link expectations: one link or every link, any figure of links.json or a ratio", "[sim]") {
  const auto one = [](bool every, DroneId from, DroneId to, std::string stat, std::optional<double> lo,
                      std::optional<double> hi) {
    Expectations e;
    e.links.push_back({every, from, to, std::move(stat), lo, hi});
    return e;
  };
  const json m = metrics(1, 0);
  CHECK(oks(one(false, 1, 2, "longest_outage_s", std::nullopt, 2.0), m) == std::vector<bool>{true});
  CHECK(oks(one(false, 1, 2, "longest_outage_s", std::nullopt, 1.9), m) == std::vector<bool>{false});
  CHECK(oks(one(false, 1, 2, "delivered_fraction", 0.9, std::nullopt), m) == std::vector<bool>{true});   // 90 / 100
  CHECK(oks(one(false, 1, 2, "lost_fraction", std::nullopt, 0.09), m) == std::vector<bool>{false});      // 10 / 100
  CHECK(oks(one(true, 0, 0, "latency_s.max", std::nullopt, 0.25), m) == std::vector<bool>{true});
  CHECK(oks(one(true, 0, 0, "delivered_fraction", 0.95, std::nullopt), m) == std::vector<bool>{false});  // 1 -> 2
  const auto missing = sim::check_expectations(one(false, 1, 3, "lost", 0.0, std::nullopt), m, sim::LinksJson(links()));
  CHECK((!missing[0].ok && missing[0].actual == "no such link in links.json"));
  const auto absent = sim::check_expectations(one(false, 1, 2, "reads.fresh", 0.0, std::nullopt), m, sim::LinksJson(links()));
  CHECK_FALSE(absent[0].ok);  // the figure is not in this links.json: fails, never passes silently
}

TEST_CASE("every figure an expectation may name is in the links.json of a real run", "[sim]") {
  Scenario s = load_scenario_file(std::string(SWARMSIM_SOURCE_DIR) + "/scenarios/stress/crossing-tcp-k5-0.5.yaml");
  s.duration_s = 0.5;
  const sim::RunOutput out = sim::run_inproc(s);
  REQUIRE(out.links.json().size() == 2);
  for (const std::string& stat : link_stat_names()) {
    INFO(stat);
    Expectations e;
    e.links.push_back({true, 0, 0, stat, -1e300, std::nullopt});  // any finite value passes
    CHECK(sim::check_expectations(e, out.metrics, out.links)[0].ok);
  }
}
