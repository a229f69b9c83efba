// The `expect:` section: read strictly, written back equal, errors naming file, line and key; the
// shipped thesis scenarios carry theirs.
#include <catch2/catch.hpp>

#include "scenario_compare.hpp"
#include "swarmsim/scenario/load.hpp"
#include "swarmsim/scenario/overrides.hpp"

using namespace swarmsim;
using Catch::Matchers::Contains;

namespace {

const std::string kTwo = R"(name: two
duration: 1
drones:
  - {id: 1, reference: [0, 0, -1], start: {position: [0, 0, 0]}}
  - {id: 2, reference: [1, 0, -1], start: {position: [1, 0, 0]}}
  - {id: 3, kind: virtual, reference: [3, 0, -1]}
)";

Scenario with_expect(const std::string& expect) { return load_scenario_string(kTwo + expect, "e.yaml"); }

std::string error_of(const std::string& expect) {
  try {
    with_expect(expect);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("expect: every key reads, writes back and loads back equal", "[scenario]") {
  const Scenario s = with_expect(R"(expect:
  collision: false
  min_distance_at_least: 0.25
  pairs: [{pair: [2, 1], min_distance_at_least: 0.5}]
  final_position_error_below: 0.01
  sane: true
  run_status: ok
  links:
    - {from: 1, to: 2, stat: longest_outage_s, at_most: 2}
    - {stat: delivered_fraction, at_least: 0.9, at_most: 1}
)");
  const Expectations& e = s.expect;
  CHECK(e.collision == false);
  CHECK(e.min_distance_at_least_m == 0.25);
  REQUIRE(e.pairs.size() == 1);
  CHECK((e.pairs[0].a == 2 && e.pairs[0].b == 1 && e.pairs[0].min_distance_at_least_m == 0.5));
  CHECK(e.final_position_error_below_m == 0.01);
  CHECK(e.sane == true);
  CHECK(e.run_status == std::string("ok"));
  REQUIRE(e.links.size() == 2);
  CHECK((!e.links[0].every && e.links[0].from == 1 && e.links[0].to == 2 && e.links[0].at_most == 2.0 && !e.links[0].at_least));
  CHECK((e.links[1].every && e.links[1].stat == "delivered_fraction" && e.links[1].at_least == 0.9));
  const Scenario back = load_scenario_string(scenario_to_yaml(s), "e.yaml");  // same name: same "Read from" line
  require_equal(s, back);
  CHECK(scenario_to_yaml(back) == scenario_to_yaml(s));
}

TEST_CASE("a scenario without expect: writes none and has none", "[scenario]") {
  const Scenario s = with_expect("");
  CHECK(s.expect.empty());
  CHECK(scenario_to_yaml(s).find("expect") == std::string::npos);
}

TEST_CASE("expect: errors name the file, line and key", "[scenario]") {
  CHECK_THAT(error_of("expect:\n  colision: true\n"), Contains("e.yaml:8:3: expect.colision: unknown key"));
  CHECK_THAT(error_of("expect: {}\n"), Contains("expect: empty"));
  CHECK_THAT(error_of("expect:\n  collision: maybe\n"), Contains("expect.collision: expected true or false"));
  CHECK_THAT(error_of("expect:\n  min_distance_at_least: -1\n"), Contains("expect.min_distance_at_least"));
  CHECK_THAT(error_of("expect:\n  run_status: fine\n"), Contains("expect.run_status"));
  CHECK_THAT(error_of("expect:\n  pairs: [{pair: [1, 9], min_distance_at_least: 1}]\n"),
             Contains("expect.pairs[0].pair: no drone with id 9"));
  CHECK_THAT(error_of("expect:\n  pairs: [{pair: [1, 1], min_distance_at_least: 1}]\n"), Contains("two different drones"));
  CHECK_THAT(error_of("expect:\n  links: [{from: 1, to: 3, stat: lost, at_most: 1}]\n"),
             Contains("expect.links[0].to: drone 3 is virtual"));
  CHECK_THAT(error_of("expect:\n  links: [{from: 1, stat: lost, at_most: 1}]\n"), Contains("give from and to"));
  CHECK_THAT(error_of("expect:\n  links: [{stat: lateness, at_most: 1}]\n"), Contains("expect.links[0].stat"));
  CHECK_THAT(error_of("expect:\n  links: [{stat: lost}]\n"), Contains("give at_least, at_most or both"));
  CHECK_THAT(error_of("expect:\n  links: [{stat: lost, at_least: 2, at_most: 1}]\n"), Contains("must be >= at_least"));
}

TEST_CASE("the shipped thesis scenarios carry the expectations the thesis gives", "[scenario]") {
  const auto load = [](const std::string& stem) {
    return load_scenario_file(std::string(SWARMSIM_SOURCE_DIR) + "/scenarios/thesis/" + stem + ".yaml").expect;
  };
  CHECK(load("crossing-k5-0").collision == true);          // thesis 4.3: min d_12 = 0.0156 m
  CHECK(load("crossing-k5-0.5").collision == false);       // thesis 4.3: min d_12 = d_12(t_0) = 0.2757 m
  CHECK(load("crossing-k5-0.5").min_distance_at_least_m == 0.2757);
  CHECK(load("virtual-k5-1").min_distance_at_least_m > 0.3360);  // above the k5 = 0 run's thesis value
  CHECK(load("swap8-k0").collision == true);
  for (const char* stem : {"step-single", "virtual-k5-0", "virtual-k5-1", "crossing-k5-0", "crossing-k5-0.5", "swap8-k0",
                           "swap8-kavoid"})
    CHECK_FALSE(load(stem).empty());
}

TEST_CASE("path overrides set any key of the file before it is read", "[scenario]") {
  const std::string f = std::string(SWARMSIM_SOURCE_DIR) + "/scenarios/thesis/crossing-k5-0.5.yaml";
  const Scenario s = load_scenario_file(
      f, {{"seed", "7"}, {"links.default", "thesis-udp"}, {"drones[1].start.position", "[-0.2, 0.01, 0]"},
          {"faults.lease", "0.25"}, {"actuator_limits.f_max", "2"}, {"actuator_limits.tau_max", "0.01"}});
  CHECK(s.seed == 7);
  CHECK(s.links.default_link.preset == "thesis-udp");
  CHECK(s.drones[1].initial.rho_W == Vec3(-0.2, 0.01, 0));
  CHECK(s.faults.lease_s == 0.25);
  CHECK((s.limits.enabled && s.limits.f_max_N == 2.0));
  const auto err = [&](const std::string& path, const std::string& value) {
    try {
      load_scenario_file(f, {{path, value}});
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  CHECK_THAT(err("seeed", "3"), Contains("seeed: unknown key"));
  CHECK_THAT(err("seed", "-3"), Contains("seed"));
  CHECK_THAT(err("seed", "x"), Contains("seed: expected an integer"));
  CHECK_THAT(err("links.default.delay", "0.1"), Contains("links.default is 'ideal', not a map"));
  CHECK_THAT(err("drones[5].kind", "virtual"), Contains("drones has 2 entries: no index 5"));
  CHECK_THAT(err("drones.x", "1"), Contains("drones is a list, not a map"));
  CHECK_THAT(err("a..b", "1"), Contains("malformed key path"));
  CHECK_THAT(err("seed", "[1, 2"), Contains("is not YAML"));
  CHECK_THAT(err("seed", ""), Contains("no value after '='"));
}
