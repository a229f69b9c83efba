// Regressions found by the scenario fuzzer (tests/faults): inputs that hung the loader, ran zero
// or overflowing tick counts, or gave error messages that were not one readable line.
#include <catch2/catch.hpp>

#include <algorithm>
#include <string>

#include "swarmsim/scenario/load.hpp"

using swarmsim::load_scenario_string;
using swarmsim::ScenarioError;

namespace {

const char* const kFile = "hostile.yaml";
const std::string kDrones = "drones:\n  - id: 1\n    reference: [1, 0, -1]\n    start: {position: [0, 0, 0]}\n";

// The ScenarioError that loading `yaml` throws (fails the test if it loads).
ScenarioError error_of(const std::string& yaml) {
  try {
    load_scenario_string(yaml, kFile);
  } catch (const ScenarioError& e) {
    return e;
  }
  FAIL("loaded without a ScenarioError:\n" << yaml.substr(0, 400));
  throw std::logic_error("unreachable");
}

}  // namespace

TEST_CASE("an alias bomb is rejected instead of expanded (it used to hang the duplicate-key check)",
          "[scenario][errors][hostile]") {
  // 9^12 uses of the scalar x through 12 levels of aliases, under a key nothing reads.
  std::string bomb = "lol0: &l0 [x, x, x, x, x, x, x, x, x]\n";
  for (int k = 1; k <= 12; ++k) {
    bomb += "lol" + std::to_string(k) + ": &l" + std::to_string(k) + " [";
    for (int r = 0; r < 9; ++r) bomb += std::string(r ? ", " : "") + "*l" + std::to_string(k - 1);
    bomb += "]\n";
  }
  const ScenarioError e = error_of("name: t\nduration: 1\n" + bomb + kDrones);
  INFO(e.what());
  CHECK(std::string(e.what()).find("YAML nodes with every alias expanded") != std::string::npos);
  CHECK(e.line >= 3);  // inside the bomb (line 3 onwards), not at the root
  CHECK(e.key.rfind("lol", 0) == 0);
}

TEST_CASE("YAML nested beyond the parser's limit says so, with the line", "[scenario][errors][hostile]") {
  // 600 levels of maps, one per line: yaml-cpp stops at 500 levels with the message "bad file".
  std::string deep = "name: t\nduration: 1\nx:\n";
  for (int i = 1; i <= 600; ++i) deep += std::string(2 * i, ' ') + "k:\n";
  const ScenarioError e = error_of(deep + kDrones);
  CHECK_THAT(std::string(e.what()), Catch::Matchers::Contains("YAML nested too deep (limit 500 levels) at line "));
  CHECK(e.line > 400);  // where the limit was crossed, not the top of the file
  CHECK(e.line <= 603);
  // The same in flow style on one line.
  const ScenarioError f = error_of("name: t\nduration: 1\nx: " + std::string(600, '[') + std::string(600, ']') + "\n" + kDrones);
  CHECK_THAT(std::string(f.what()), Catch::Matchers::Contains("nested too deep (limit 500 levels) at line 3"));
  CHECK(f.line == 3);
}

TEST_CASE("an alias inside its own anchor is refused, not followed for ever", "[scenario][errors][hostile]") {
  const ScenarioError e = error_of("name: t\nduration: 1\nx: &a [1, *a]\n" + kDrones);
  CHECK_THAT(std::string(e.what()), Catch::Matchers::Contains("levels with every alias expanded"));
  CHECK(e.line == 3);
}

TEST_CASE("duration must cover at least one control tick and at most 2^53 of them", "[scenario][errors][hostile]") {
  // 0.001 s at 200 Hz is 0.2 ticks: the run had 0 ticks and still wrote results.
  const ScenarioError short_run = error_of("name: t\nduration: 0.001\n" + kDrones);
  CHECK(short_run.key == "duration");
  CHECK(short_run.line == 2);
  CHECK(std::string(short_run.what()).find("at least one control tick (1 / control_rate = 0.005 s)") != std::string::npos);
  const ScenarioError slow_rate = error_of("name: t\nduration: 10\ncontrol_rate: 1e-300\nplant_rate: 1e-300\n" + kDrones);
  CHECK(slow_rate.key == "duration");
  // 1e15 s x 200 Hz = 2e17 ticks > 2^53 = 9.007e15.
  const ScenarioError long_run = error_of("name: t\nduration: 1e15\n" + kDrones);
  CHECK(long_run.key == "duration");
  CHECK(std::string(long_run.what()).find("more than 2^53 control ticks") != std::string::npos);
  // 2^53 / 200 Hz = 4.5e13 s is the longest; 4e13 s loads.
  CHECK(load_scenario_string("name: t\nduration: 4e13\n" + kDrones, kFile).duration_s == 4e13);
  CHECK(load_scenario_string("name: t\nduration: 0.005\n" + kDrones, kFile).duration_s == 0.005);  // exactly one tick
}

TEST_CASE("plant_rate / control_rate must fit the int substep count", "[scenario][errors][hostile]") {
  // 2^63 Hz / 200 Hz = 4.6e16 substeps: passed the integer-multiple check (relative tolerance),
  // then overflowed the int; the run never ended.
  const ScenarioError e = error_of("name: t\nduration: 1\nplant_rate: 9223372036854775808\n" + kDrones);
  CHECK(e.key == "plant_rate");
  CHECK(e.line == 3);
  CHECK(std::string(e.what()).find("more than 2^31 - 1 RK4 substeps") != std::string::npos);
  const auto widest = load_scenario_string(
      "name: t\nduration: 1\ncontrol_rate: 1\nplant_rate: 2147483647\nfaults: {lease: 4}\n" + kDrones, kFile);
  CHECK(widest.plant_rate_hz / widest.control_rate_hz == 2147483647.0);  // 2^31 - 1 substeps, the largest
}

TEST_CASE("an error message is one line: control bytes escaped, long keys and values cut", "[scenario][errors][hostile]") {
  const ScenarioError e = error_of("name: \"a\\nb\\e[31m\"\nduration: 1\n" + kDrones);
  const std::string what = e.what();
  INFO(what);
  CHECK(what.find('\n') == std::string::npos);
  CHECK(what.find('\x1b') == std::string::npos);
  CHECK(what.find("got 'a\\nb\\x1b[31m'") != std::string::npos);

  const std::string key(1000, 'k');  // YAML caps an implicit key at 1024 characters
  const ScenarioError big_key = error_of("name: t\nduration: 1\n" + key + ": 1\n" + kDrones);
  CHECK(big_key.key == key);  // the exception keeps it whole
  CHECK(std::string(big_key.what()).size() < 400);
  CHECK(std::string(big_key.what()).find("... (1000 bytes): unknown key") != std::string::npos);
  const std::string value(1000000, 'v');
  const std::string big_value = error_of("name: t\nduration: 1\nfeedforward: " + value + "\n" + kDrones).what();
  CHECK(big_value.size() < 1000);
  CHECK(big_value.find("feedforward: 'vvv") != std::string::npos);
  CHECK(big_value.find("... (") != std::string::npos);
}
