// The `agents:` section (docs/SCENARIO.md): defaults off, overrides from the default, the round trip
// through scenario_to_yaml, and every error naming file, line and key.
#include <catch2/catch.hpp>

#include "scenario_error.hpp"

#include <string>

#include "swarmsim/scenario/load.hpp"

using namespace swarmsim;

namespace {
const char* const kFile = "agents.yaml";

// A valid two-drone scenario on the ground (lines 1-8), then `tail` from line 9.
std::string base(const std::string& tail, const std::string& top = "") {
  return "name: t\n"
         "duration: 10\n"
         "drones:\n"
         "  - id: 1\n"
         "    reference: [1, 0, -1]\n"
         "    start: {position: [0, 0, 0]}\n"
         "  - id: 2\n"
         "    reference: [-1, 0, -1]\n" +
         std::string("    start: {position: [0.5, 0, ") + (top.empty() ? "0" : top) + "]}\n" + tail;
}

void require_error(const std::string& yaml, const std::string& key, int line, const std::string& reason) {
  swarmsim::test::require_scenario_error(yaml, kFile, key, line, {reason});
}
}  // namespace

TEST_CASE("agents: off by default, and a file without the section is written without it", "[scenario][agents]") {
  const Scenario s = load_scenario_string(base(""), kFile);
  CHECK(s.agents == AgentsSpec{});
  CHECK(scenario_to_yaml(s).find("agents:") == std::string::npos);
}

TEST_CASE("agents: default and overrides, written back and read equal", "[scenario][agents]") {
  const std::string yaml = base(
      "agents:\n"                                                  // 10
      "  default:\n"
      "    compensation: extrapolate\n"
      "    start: {gate: true, clock_offset: 0.02}\n"
      "    estimate: {lag: [0.05, 0.05, 0.1], noise_p: [0.01, 0.01, 0.005], bias_v: [0, 0.01, 0]}\n"
      "  overrides:\n"
      "    - id: 2\n"
      "      start: {init: 0.75}\n"
      "      estimate: {flow_coupling: true}\n");
  const Scenario s = load_scenario_string(yaml, kFile);
  const AgentModel& d = s.agents.default_agent;
  CHECK(d.compensation == Compensation::extrapolate);
  CHECK(d.start.gate);
  CHECK(d.start.init_s == 0.0);
  CHECK(d.start.clock_offset_s == 0.02);
  CHECK(d.estimate.enabled);
  CHECK(d.estimate.lag_s == Vec3(0.05, 0.05, 0.1));
  CHECK(d.estimate.bias_v_mps == Vec3(0, 0.01, 0));
  CHECK_FALSE(d.estimate.flow_coupling);
  const AgentModel& o = s.agents.for_drone(2);
  CHECK(o.start.init_s == 0.75);
  CHECK(o.start.gate);                      // from the default
  CHECK(o.compensation == Compensation::extrapolate);
  CHECK(o.estimate.flow_coupling);
  CHECK(o.estimate.lag_s == d.estimate.lag_s);
  CHECK(&s.agents.for_drone(1) == &s.agents.default_agent);
  Scenario back = load_scenario_string(scenario_to_yaml(s), "back.yaml");
  CHECK(back.agents == s.agents);
  back.source_file = s.source_file;  // the "# Read from:" line
  CHECK(scenario_to_yaml(back) == scenario_to_yaml(s));
}

TEST_CASE("agents: every error names file, line and key", "[scenario][agents]") {
  require_error(base("agents:\n  default:\n    compensation: smith\n"), "agents.default.compensation", 12, "one of");
  require_error(base("agents:\n  default:\n    colour: red\n"), "agents.default.colour", 12, "unknown key");
  require_error(base("agents:\n  default:\n    start: {init: -1}\n"), "agents.default.start.init", 12, "must be in [0");
  require_error(base("agents:\n  default:\n    start: {clock_offset: 1e9}\n"), "agents.default.start.clock_offset", 12,
                "must be in");
  require_error(base("agents:\n  default:\n    start: {gate: maybe}\n"), "agents.default.start.gate", 12, "");
  require_error(base("agents:\n  default:\n    estimate: {lag: [0, -0.1, 0]}\n"), "agents.default.estimate.lag", 12,
                "must be >= 0");
  require_error(base("agents:\n  default:\n    estimate: {noise_v: [0, 0, -1]}\n"), "agents.default.estimate.noise_v",
                12, "must be >= 0");
  require_error(base("agents:\n  default:\n    estimate: {min_height: 0}\n"), "agents.default.estimate.min_height",
                12, "must be in");
  require_error(base("agents:\n  default:\n    estimate: yes\n"), "agents.default.estimate", 12, "expected a map or 'none'");
  require_error(base("agents:\n  overrides:\n    - id: 1\n    - id: 1\n"), "agents.overrides[1].id", 13,
                "duplicate agent override");
  require_error(base("agents:\n  overrides:\n    - id: 3\n"), "agents.overrides[0].id", 12, "no drone with id 3");
  require_error(base("  - id: 5\n    kind: virtual\n    reference: [0, 1, -1]\nagents:\n  overrides:\n    - id: 5\n"),
                "agents.overrides[0].id", 15, "is virtual: it has no agent");
  // A late or gated agent's drone must rest on the ground: its motors are off until then.
  require_error(base("agents:\n  default:\n    start: {gate: true}\n", "-1"), "drones[1].start.position", 9,
                "must rest on the ground");
  // Compensation extrapolates already: not on top of stale: predict.
  require_error(base("links: {default: {preset: thesis-tcp, stale: predict}}\n"
                     "agents:\n  default:\n    compensation: model\n"),
                "agents.default.compensation", 13, "stale: predict");
  require_error(base("feedforward: full\nagents:\n  default:\n    compensation: model\n"), "feedforward", 10,
                "cannot run with an `agents:` model");
}
