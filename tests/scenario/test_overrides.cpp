// `--set` path overrides (overrides.hpp): a VALUE gets every check a file gets, and setting through
// a node an anchor shares changes that one use only.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "swarmsim/scenario/load.hpp"
#include "swarmsim/scenario/overrides.hpp"

using namespace swarmsim;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

// Two drones whose gains and k_att are one anchored node each, used by both.
const char* const kShared = R"(name: shared
duration: 1
drones:
  - id: 1
    reference: [1, 0, -1]
    start: {position: [0, 0, 0]}
    gains: &g {kp: 3, kv: 1, k_avoid: 0}
    attitude: {k_att: &k [0.9, 1.0, 1.1]}
  - id: 2
    reference: [-1, 0, -1]
    start: {position: [0, 2, 0]}
    gains: *g
    attitude: {k_att: *k}
)";

// `yaml` written to a file of its own for the test's lifetime.
struct TempScenario {
  fs::path path;
  explicit TempScenario(const std::string& yaml)
      : path(fs::temp_directory_path() / ("swarmsim-overrides-" + std::to_string(::getpid()) + ".yaml")) {
    std::ofstream(path) << yaml;
  }
  ~TempScenario() { fs::remove(path); }
};

std::string set_error(const std::string& path, const std::string& value) {
  const TempScenario f(kShared);
  try {
    load_scenario_file(f.path.string(), {{path, value}});
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("a --set value with aliases is held to the file's node limit before it is expanded", "[scenario][hostile]") {
  // l_k is 10 aliases of l_(k-1), l0 10 scalars: l0..l4 expand to 123 455 nodes, l5 to 1 111 111 more,
  // so the limit (10^6) is crossed inside l5.
  std::string bomb = "{l0: &l0 [x, x, x, x, x, x, x, x, x, x]";
  for (int k = 1; k <= 5; ++k) {
    bomb += ", l" + std::to_string(k) + ": &l" + std::to_string(k) + " [";
    for (int r = 0; r < 10; ++r) bomb += std::string(r ? ", " : "") + "*l" + std::to_string(k - 1);
    bomb += "]";
  }
  bomb += "}";
  CHECK_THAT(set_error("name", bomb), Contains("name.l5[") && Contains("YAML nodes with every alias expanded"));
}

TEST_CASE("a --set value nested beyond the parser's limit says so, as in a file", "[scenario][hostile]") {
  CHECK_THAT(set_error("name", std::string(600, '[') + std::string(600, ']')),
             Contains("name: YAML nested too deep (limit 500 levels) at line 1"));
}

TEST_CASE("a --set map with a key written twice is refused, as in a file", "[scenario]") {
  CHECK_THAT(set_error("links.default", "{preset: ideal, delay: 0.1, delay: 0.2}"),
             Contains("links.default.delay: duplicate key (first at line 1)"));
  CHECK_THAT(set_error("drones[0].gains", "{kp: 1, kp: 2}"), Contains("drones[0].gains.kp: duplicate key"));
}

TEST_CASE("--set through a node an anchor shares changes that one drone only", "[scenario]") {
  const TempScenario f(kShared);
  const Scenario plain = load_scenario_file(f.path.string());
  REQUIRE(plain.drones[1].gains.kp == 3.0);
  const Scenario s = load_scenario_file(f.path.string(), {{"drones[0].gains.kp", "5"}, {"drones[1].attitude.k_att[0]", "2"}});
  CHECK(s.drones[0].gains.kp == 5.0);
  CHECK(s.drones[1].gains.kp == 3.0);  // the other use of &g as written
  CHECK(s.drones[0].gains.kv == 1.0);  // the copy keeps the anchor's other keys
  CHECK(s.drones[1].attitude.k_att == Vec3(2.0, 1.0, 1.1));
  CHECK(s.drones[0].attitude.k_att == Vec3(0.9, 1.0, 1.1));
  const Scenario whole = load_scenario_file(f.path.string(), {{"drones[1].gains", "{kp: 4}"}});
  CHECK(whole.drones[0].gains.kp == 3.0);
  CHECK(whole.drones[1].gains.kp == 4.0);
}

TEST_CASE("an unshared node keeps its line in the file after a --set beside it", "[scenario]") {
  // drones[0].gains.kv = -1 is refused at its line (7) though drones[0].gains.kp was set in that map.
  std::string yaml = kShared;
  yaml.replace(yaml.find("gains: &g {kp: 3, kv: 1, k_avoid: 0}"), 36, "gains: {kp: 3, kv: -1, k_avoid: 0}");
  yaml.replace(yaml.find("gains: *g"), 9, "gains: {kp: 3, kv: 1, k_avoid: 0}");
  const TempScenario f(yaml);
  try {
    load_scenario_file(f.path.string(), {{"drones[0].gains.kp", "5"}});
    FAIL("loaded with kv = -1");
  } catch (const ScenarioError& e) {
    CHECK(e.line == 7);
    CHECK(e.key == "drones[0].gains.kv");
  }
}

TEST_CASE("a --set value is typed as written: a quoted or tagged number is a string", "[scenario][errors]") {
  CHECK_THAT(set_error("collision_radius", "\"0.1\""), Contains("collision_radius: expected a number") && Contains("in quotes"));
  CHECK_THAT(set_error("seed", "!!str 7"), Contains("seed: expected an integer") && Contains("tagged !!str"));
  CHECK_THAT(set_error("expect", "{collision: yes}"), Contains("expect.collision: expected true or false, got 'yes'"));
  CHECK_THAT(set_error("collision_radius", "0.1"), Contains("(no error)"));
}
