// links.overrides may only join flying drones of the scenario (scenario_validate.cpp).
#include <catch2/catch.hpp>

#include "sweep_fixtures.hpp"
#include "swarmsim/scenario/load.hpp"

using namespace swarmsim;
using Catch::Matchers::Contains;

namespace {

std::string yaml_with_overrides(const std::string& overrides) {
  return "name: ov\nduration: 1\ndrones:\n"
         "  - {id: 1, reference: [0, 0, -1], start: {position: [0, 0, 0]}}\n"
         "  - {id: 2, reference: [1, 0, -1], start: {position: [1, 0, 0]}}\n"
         "  - {id: 5, kind: virtual, reference: [2, 0, -1]}\n"
         "links:\n  default: thesis-tcp\n  overrides:\n" + overrides;
}

ScenarioError error_of(const std::string& yaml) {
  try {
    load_scenario_string(yaml, "ov.yaml");
  } catch (const ScenarioError& e) {
    return e;
  }
  FAIL("no error");
  throw;
}

}  // namespace

SCENARIO("an override naming an absent or virtual drone is rejected with its key path", "[sweep]") {
  GIVEN("a scenario built in code") {
    Scenario s = sweep_test::short_tcp_crossing(1.0);  // drones 1, 2; overrides 1 -> 2, 2 -> 1
    CHECK_NOTHROW(validate_scenario(s));
    WHEN("an override from 2 to 3 is added (no drone 3)") {
      s.links.overrides[{2, 3}] = s.links.default_link;
      THEN("the error names links.overrides[2].to: index in (from, to) order") {
        CHECK_THROWS_WITH(validate_scenario(s), Contains("links.overrides[2].to: no drone with id 3 (link 2 -> 3)"));
      }
    }
    WHEN("an override from 0 to 1 is added (no drone 0)") {
      s.links.overrides[{0, 1}] = s.links.default_link;
      THEN("it is links.overrides[0].from") {
        CHECK_THROWS_WITH(validate_scenario(s), Contains("links.overrides[0].from: no drone with id 0"));
      }
    }
  }
  GIVEN("scenario text") {
    THEN("valid ids load") {
      CHECK_NOTHROW(load_scenario_string(yaml_with_overrides("    - {from: 1, to: 2, delay: 0.1}\n"), "ov.yaml"));
    }
    THEN("an absent id fails with the key path and a line in the file") {
      const ScenarioError e = error_of(yaml_with_overrides("    - {from: 1, to: 7}\n"));
      CHECK(e.key == "links.overrides[0].to");
      CHECK_THAT(e.what(), Contains("no drone with id 7"));
      CHECK(e.line > 0);
    }
    THEN("a virtual drone fails and points at its kind") {
      const ScenarioError e = error_of(yaml_with_overrides("    - {from: 5, to: 1}\n"));
      CHECK(e.key == "links.overrides[0].from");
      CHECK_THAT(e.what(), Contains("drone 5 is virtual") && Contains("drones[2].kind"));
    }
  }
}
