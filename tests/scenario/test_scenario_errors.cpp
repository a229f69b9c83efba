// Every validation error of the scenario format: the thrown ScenarioError names the file, the
// line (counted by hand in the YAML literals below; line 1 is the text right after R"( ),
// the full key path and the reason.
#include <catch2/catch.hpp>

#include "scenario_error.hpp"

#include <charconv>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "swarmsim/scenario/load.hpp"

using swarmsim::load_scenario_string;
using swarmsim::ScenarioError;

namespace {

const char* const kFile = "mem.yaml";

void require_error_all(const std::string& yaml, const std::string& key, int line,
                       const std::vector<std::string>& reasons) {
  swarmsim::test::require_scenario_error(yaml, kFile, key, line, reasons);
}

void require_error(const std::string& yaml, const std::string& key, int line, const std::string& reason) {
  require_error_all(yaml, key, line, {reason});
}

// A valid two-drone scenario (lines 1-9) that the cases below vary one line at a time.
std::string two_drones(const std::string& top = "", const std::string& d1 = "", const std::string& d2 = "") {
  return top +
         "name: t\n"
         "duration: 10\n"
         "drones:\n"
         "  - id: 1\n"
         "    reference: [1, 0, -1]\n"
         "    start: {position: [0, 0, 0]}\n" +
         d1 +
         "  - id: 2\n"
         "    reference: [-1, 0, -1]\n"
         "    start: {position: [0.5, 0, 0]}\n" +
         d2;
}

// `s` with its only occurrence of `from` replaced by `to`.
std::string edit(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  REQUIRE(at != std::string::npos);
  REQUIRE(s.find(from, at + 1) == std::string::npos);
  return s.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("the two-drone base scenario of these tests is valid", "[scenario][errors]") {
  const auto s = load_scenario_string(two_drones(), kFile);
  REQUIRE(s.drones.size() == 2);
  CHECK(s.source_file == kFile);
}

TEST_CASE("unknown keys are rejected at every level", "[scenario][errors]") {
  require_error(two_drones("colour: red\n"), "colour", 1, "unknown key");
  require_error(two_drones("", "    colour: red\n"), "drones[0].colour", 7, "unknown key");
  require_error(two_drones("", "", "    gains: {kp: 3, kpp: 1}\n"), "drones[1].gains.kpp", 10, "unknown key");
  require_error(edit(two_drones(), "{position: [0, 0, 0]}", "{position: [0, 0, 0], pos: 1}"),
                "drones[0].start.pos", 6, "unknown key");
  require_error(two_drones("formation: {rho_f: [0, 0, 0], rho: 1}\n"), "formation.rho", 1, "unknown key");
  require_error(two_drones("defaults:\n  gains: {kp: 3}\n  mass: 1\n"), "defaults.mass", 3, "unknown key");
  require_error(two_drones("actuator_limits: {f_max: 1, tau_max: 0.1, f_mn: 0}\n"), "actuator_limits.f_mn", 1,
                "unknown key");
  require_error(two_drones("", "", "    body: {mass: 0.1, inertia: [1, 2, 3], J: 1}\n"), "drones[1].body.J", 10,
                "unknown key");
}

TEST_CASE("a key written twice in one map is rejected at the second", "[scenario][errors]") {
  require_error(two_drones("duration: 5\n"), "duration", 3, "duplicate key (first at line 1)");
  require_error(two_drones("", "    gains: {kp: 3, kp: 4}\n"), "drones[0].gains.kp", 7, "duplicate key (first at line 7)");
}

TEST_CASE("missing required keys are named", "[scenario][errors]") {
  require_error("duration: 10\ndrones:\n  - id: 1\n    reference: [1, 0, -1]\n    start: {position: [0, 0, 0]}\n",
                "name", 1, "missing required");
  require_error("name: t\ndrones:\n  - id: 1\n    reference: [1, 0, -1]\n    start: {position: [0, 0, 0]}\n",
                "duration", 1, "missing required");
  require_error("name: t\nduration: 10\n", "drones", 1, "missing required");
  require_error("name: t\nduration: 10\ndrones:\n  - reference: [1, 0, -1]\n    start: {position: [0, 0, 0]}\n",
                "drones[0].id", 4, "missing required");
  require_error("name: t\nduration: 10\ndrones:\n  - id: 1\n    start: {position: [0, 0, 0]}\n",
                "drones[0].reference", 4, "missing required");
  require_error("name: t\nduration: 10\ndrones:\n  - id: 1\n    reference: [1, 0, -1]\n", "drones[0].start", 4,
                "a flying drone needs a start");
  require_error("name: t\nduration: 10\ndrones:\n  - id: 1\n    reference: [1, 0, -1]\n    start: {velocity: [0, 0, 0]}\n",
                "drones[0].start.position", 6, "missing required");
  require_error(two_drones("actuator_limits: {f_min: 0, tau_max: 0.1}\n"), "actuator_limits.f_max", 1,
                "missing required");
}

TEST_CASE("values that are not numbers are rejected", "[scenario][errors]") {
  require_error(two_drones("control_rate: fast\n"), "control_rate", 1, "expected a number");
  require_error(two_drones("", "", "    gains: {kv: [1]}\n"), "drones[1].gains.kv", 10, "expected a number");
  require_error(two_drones("formation: {rho_f: [0, zero, 0]}\n"), "formation.rho_f[1]", 1, "expected a number");
  require_error(two_drones("formation: {rho_f: [0, 0]}\n"), "formation.rho_f", 1, "expected a list of 3 numbers");
  require_error(two_drones("", "    gains: {k_avoid: }\n"), "drones[0].gains.k_avoid", 7, "expected a number");
  require_error(two_drones("seed: 1.5\n"), "seed", 1, "expected an integer");
  require_error(two_drones("seed: -1\n"), "seed", 1, "must be in [0,");
  require_error("name: t\nduration: 10\ndrones:\n  - id: one\n    reference: [1, 0, -1]\n    start: {position: [0, 0, 0]}\n",
                "drones[0].id", 4, "expected an integer");
}

TEST_CASE("a number is a plain YAML number and a boolean is true or false (no quotes, tags, hex, yes)",
          "[scenario][errors]") {
  require_error(two_drones("control_rate: \"200\"\n"), "control_rate", 1, "expected a number (plain decimal, no quotes or tag), got '200' in quotes");
  require_error(two_drones("control_rate: '200'\n"), "control_rate", 1, "got '200' in quotes");
  require_error(two_drones("control_rate: !!str 200\n"), "control_rate", 1, "got '200' tagged !!str");
  require_error(two_drones("control_rate: !!float 200\n"), "control_rate", 1, "tagged !!float");
  require_error(two_drones("control_rate: 0x10\n"), "control_rate", 1, "got '0x10'");
  require_error(two_drones("formation: {rho_f: [0, \"1\", 0]}\n"), "formation.rho_f[1]", 1, "got '1' in quotes");
  require_error(two_drones("seed: 0x10\n"), "seed", 1, "expected an integer (plain decimal digits), got '0x10'");
  require_error(two_drones("seed: \"7\"\n"), "seed", 1, "got '7' in quotes");
  require_error(two_drones("seed: 0o17\n"), "seed", 1, "expected an integer");
  for (const char* word : {"yes", "Y", "on", "True", "\"true\"", "!!bool true", "1"})
    require_error(two_drones("expect:\n  collision: " + std::string(word) + "\n"), "expect.collision", 2,
                  "expected true or false, got");
  // What the schema does write stays accepted.
  const auto s = load_scenario_string(two_drones("control_rate: +2.5e2\nplant_rate: 1000.\nseed: +7\nexpect: {collision: false}\n"), kFile);
  CHECK(s.control_rate_hz == 250.0);
  CHECK(s.plant_rate_hz == 1000.0);
  CHECK(s.seed == 7u);
  CHECK(s.expect.collision == false);
}

TEST_CASE("non-finite numbers are rejected", "[scenario][errors]") {
  require_error("name: t\nduration: .nan\ndrones:\n  - id: 1\n    reference: [1, 0, -1]\n    start: {position: [0, 0, 0]}\n",
                "duration", 2, "must be finite");
  require_error(two_drones("", "    gains: {kp: .inf}\n"), "drones[0].gains.kp", 7, "must be finite");
  require_error(edit(two_drones(), "{position: [0.5, 0, 0]}", "{position: [0.5, 0, 0], velocity: [0, -.inf, 0]}"),
                "drones[1].start.velocity[1]", 9, "must be finite");
  require_error(two_drones("formation: {omega_f: [0, 0, .NaN]}\n"), "formation.omega_f[2]", 1, "must be finite");
}

TEST_CASE("position gains: kp, kv > 0 and k_avoid >= 0", "[scenario][errors]") {
  require_error(two_drones("", "    gains: {kp: 0}\n"), "drones[0].gains.kp", 7, "must be > 0");
  require_error(two_drones("", "", "    gains: {kv: -1}\n"), "drones[1].gains.kv", 10, "must be > 0");
  require_error(two_drones("", "    gains: {k_avoid: -0.1}\n"), "drones[0].gains.k_avoid", 7, "must be >= 0");
  const auto s = load_scenario_string(two_drones("", "    gains: {k_avoid: 0}\n"), kFile);
  CHECK(s.drones[0].gains.k_avoid == 0.0);
}

TEST_CASE("a bad value in defaults is reported where it is written", "[scenario][errors]") {
  require_error(two_drones("defaults:\n  gains: {kp: -3}\n"), "defaults.gains.kp", 2,
                "must be > 0, got -3 (inherited by drones[0].gains.kp)");
  // A drone that overrides the bad default is fine; the next one inherits it.
  require_error(two_drones("defaults:\n  body: {mass: 0}\n", "    body: {mass: 0.1}\n"), "defaults.body.mass", 2,
                "(inherited by drones[1].body.mass)");
}

TEST_CASE("body: mass and inertia > 0", "[scenario][errors]") {
  require_error(two_drones("", "    body: {mass: 0}\n"), "drones[0].body.mass", 7, "must be > 0 kg");
  require_error(two_drones("", "", "    body: {inertia: [1e-4, -1e-4, 1e-4]}\n"), "drones[1].body.inertia", 10,
                "components must be > 0");
}

TEST_CASE("attitude gains: k_w, k_R > 0, k_att positive and pairwise distinct", "[scenario][errors]") {
  require_error(two_drones("", "    attitude: {k_w: 0}\n"), "drones[0].attitude.k_w", 7, "must be > 0");
  require_error(two_drones("", "    attitude: {k_R: -70}\n"), "drones[0].attitude.k_R", 7, "must be > 0");
  require_error(two_drones("", "", "    attitude: {k_att: [0.9, 0, 1.1]}\n"), "drones[1].attitude.k_att", 10,
                "components must be > 0");
  require_error(two_drones("", "", "    attitude: {k_att: [0.9, 1.1, 1.1]}\n"), "drones[1].attitude.k_att", 10,
                "pairwise distinct");
  require_error(two_drones("", "    attitude: {k_att: [1, 0.9, 1]}\n"), "drones[0].attitude.k_att", 7,
                "pairwise distinct");
}

TEST_CASE("duplicate ids name both entries, at the later one", "[scenario][errors]") {
  require_error(edit(two_drones(), "id: 2", "id: 1"), "drones[1].id", 7, "duplicate id 1 (see drones[0].id at line 4)");
  require_error("name: t\nduration: 10\ndrones:\n  - id: 10000\n    reference: [1, 0, -1]\n    start: {position: [0, 0, 0]}\n",
                "drones[0].id", 4, "must be in [0, 9999]");
}

TEST_CASE("coincident references (d_ij,r < 1e-9 m) are rejected at the later entry", "[scenario][errors]") {
  require_error_all(edit(two_drones(), "[-1, 0, -1]", "[1, 0, -1]"), "drones[1].reference", 8, {"coincides with the reference of id 1", "d_ij,r = 0 m", "(see drones[0].reference at line 5)"});
  // 5e-10 m apart is still coincident; 2e-9 m apart is not (the bound is 1e-9 m).
  require_error(edit(two_drones(), "[-1, 0, -1]", "[1, 5e-10, -1]"), "drones[1].reference", 8, "d_ij,r = 5e-10 m");
  const auto apart = load_scenario_string(edit(two_drones(), "[-1, 0, -1]", "[1, 2e-9, -1]"), kFile);
  CHECK((apart.drones[1].p_r_F - apart.drones[0].p_r_F).norm() == 2e-9);  // [1, 2e-9, -1] - [1, 0, -1], exact
}

TEST_CASE("coincident starts (d_ij(0) < 1e-9 m) are rejected, a virtual drone being at its reference",
          "[scenario][errors]") {
  require_error_all(edit(two_drones(), "[0.5, 0, 0]", "[0, 0, 0]"), "drones[1].start.position", 9, {"coincides at t = 0 with id 1", "d_ij(0) = 0 m", "(see drones[0].start.position at line 6)"});
  // Virtual drone 2 sits at rho_f + p_r = [0, 0, -1] + [0, 0, 0.5] = [0, 0, -0.5], drone 1 starts there.
  const std::string virt = R"(formation: {rho_f: [0, 0, -1]}
name: t
duration: 10
drones:
  - id: 1
    reference: [1, 0, 0]
    start: {position: [0, 0, -0.5]}
  - id: 2
    kind: virtual
    reference: [0, 0, 0.5]
)";
  require_error_all(virt, "drones[1].reference", 10, {"coincides at t = 0 with id 1", "(see drones[0].start.position at line 7)"});
}

TEST_CASE("a start inside another drone's body is allowed", "[scenario][errors]") {
  // d_12(0) = 0.1 m < 2 * 0.09 m: a collision at t = 0, but a legal scenario.
  const auto s = load_scenario_string(edit(two_drones(), "[0.5, 0, 0]", "[0.1, 0, 0]"), kFile);
  CHECK((s.drones[0].initial.rho_W - s.drones[1].initial.rho_W).norm() == Approx(0.1).margin(1e-15));
}

TEST_CASE("references and starts below the ground (NED z > 0) are rejected", "[scenario][errors]") {
  // rho_f z = -1, p_r z = 1.5: W z = 0.5 > 0.
  require_error(edit(two_drones("formation: {rho_f: [0, 0, -1]}\n"), "[-1, 0, -1]", "[-1, 0, 1.5]"),
                "drones[1].reference", 9, "[-1, 0, 0.5] has z > 0");
  // R_f0 = Rx(pi) maps p_r = [1, 0, -1] to [1, 0, 1]: below the ground although p_r z < 0.
  require_error(two_drones("formation: {attitude_rpy: [3.141592653589793, 0, 0]}\n"), "drones[0].reference", 6,
                "is below the ground");
  // Rz(pi/2) keeps z: the same references are fine.
  const auto yawed = load_scenario_string(two_drones("formation: {attitude_rpy: [0, 0, 1.5707963267948966]}\n"), kFile);
  for (const auto& d : yawed.drones) CHECK((yawed.formation.q_f0 * d.p_r_F).z() == Approx(-1.0).margin(1e-15));
  require_error(edit(two_drones(), "[0.5, 0, 0]", "[0.5, 0, 0.01]"),
                "drones[1].start.position", 9, "is below the ground: z = 0.01 > 0");
}

TEST_CASE("duration, rates and collision radius must be > 0; plant_rate a multiple of control_rate",
          "[scenario][errors]") {
  const std::string tail = "drones:\n  - id: 1\n    reference: [1, 0, -1]\n    start: {position: [0, 0, 0]}\n";
  require_error("name: t\nduration: 0\n" + tail, "duration", 2, "must be > 0 s");
  // 1 Hz control, 0.5 s lease: an agent's deadline (0.25 s) would pass every tick.
  require_error("name: t\nduration: 5\ncontrol_rate: 1\nplant_rate: 1000\n" + tail, "faults.lease", 1,
                "must be at least 4 control periods (4 s at 1 Hz)");
  CHECK(load_scenario_string("name: t\nduration: 5\ncontrol_rate: 1\nplant_rate: 1000\nfaults: {lease: 4}\n" + tail, kFile)
            .faults.lease_s == 4.0);
  require_error("name: t\nduration: -1\n" + tail, "duration", 2, "must be > 0 s");
  require_error("name: t\nduration: 1\ncontrol_rate: 0\n" + tail, "control_rate", 3, "must be > 0 Hz");
  require_error("name: t\nduration: 1\nplant_rate: -5\n" + tail, "plant_rate", 3, "must be > 0 Hz");
  require_error("name: t\nduration: 1\ncontrol_rate: 300\n" + tail, "plant_rate", 1,
                "must be an integer multiple of control_rate (300 Hz), got 1000 Hz");
  require_error("name: t\nduration: 1\ncontrol_rate: 200\nplant_rate: 100\n" + tail, "plant_rate", 4,
                "integer multiple");
  require_error("name: t\nduration: 1\ncontrol_rate: 200\nplant_rate: 1100.5\n" + tail, "plant_rate", 4,
                "integer multiple");
  require_error("name: t\nduration: 1\ncollision_radius: 0\n" + tail, "collision_radius", 3, "must be > 0 m");
  const auto s = load_scenario_string("name: t\nduration: 1\ncontrol_rate: 250\nplant_rate: 750\n" + tail, kFile);
  CHECK(s.plant_rate_hz == 750.0);
}

// docs/SCENARIO.md: faults.lease in (0, 60] s and at least 4 control periods; faults.command_hold >= 0 s and
// finite. Each bound from both sides: the value on it loads, the next double beyond it is refused at its line.
TEST_CASE("faults.lease and faults.command_hold bounds, each from both sides", "[scenario][errors]") {
  const std::string tail = "drones:\n  - id: 1\n    reference: [1, 0, -1]\n    start: {position: [0, 0, 0]}\n";
  const auto text = [](double v) {  // shortest decimal that reads back as v
    char buf[64];
    return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
  };
  // `faults:` is line 5 of these files.
  const auto at = [&](double rate, const std::string& faults) {
    return "name: t\nduration: 5\ncontrol_rate: " + text(rate) + "\nplant_rate: " + text(rate * 5) +
           "\nfaults: " + faults + "\n" + tail;
  };
  const auto lease = [&](double rate, double l) { return at(rate, "{lease: " + text(l) + "}"); };
  const auto hold = [&](double h) { return at(200, "{command_hold: " + text(h) + "}"); };
  const double inf = std::numeric_limits<double>::infinity();

  SECTION("lease: at least 4 control periods (4 / rate), at 1, 200 and 250 Hz") {
    for (double rate : {1.0, 200.0, 250.0}) {
      const double min = 4.0 / rate;  // half a lease, an agent's deadline, spans two ticks
      INFO(rate << " Hz, minimum lease " << min << " s");
      const auto ok = load_scenario_string(lease(rate, min), kFile);
      CHECK(ok.faults.lease_s == min);
      require_error(lease(rate, std::nextafter(min, 0.0)), "faults.lease", 5,
                    "must be at least 4 control periods (" + text(min) + " s at " + text(rate) + " Hz)");
    }
  }
  SECTION("lease: in (0, 60] s") {
    CHECK(load_scenario_string(lease(200, 60.0), kFile).faults.lease_s == 60.0);
    require_error(lease(200, std::nextafter(60.0, inf)), "faults.lease", 5,
                  "must be in (0, 60] s, got " + text(std::nextafter(60.0, inf)));
    require_error(lease(200, 0.0), "faults.lease", 5, "must be in (0, 60] s, got 0");
    require_error(lease(200, -0.5), "faults.lease", 5, "must be in (0, 60] s, got -0.5");
    // Just above 0 the period rule refuses it: at 1e6 Hz (plant 5e6 Hz) the minimum is 4e-6 s.
    CHECK(load_scenario_string(lease(1e6, 4e-6), kFile).faults.lease_s == 4e-6);
  }
  SECTION("command_hold: >= 0 s and finite") {
    CHECK(load_scenario_string(hold(0.0), kFile).faults.command_hold_s == 0.0);
    CHECK(load_scenario_string(hold(1e300), kFile).faults.command_hold_s == 1e300);
    require_error(hold(-std::numeric_limits<double>::denorm_min()), "faults.command_hold", 5,
                  "must be >= 0 s, got " + text(-std::numeric_limits<double>::denorm_min()));
    require_error(hold(-0.1), "faults.command_hold", 5, "must be >= 0 s, got -0.1");
    require_error(at(200, "{command_hold: .inf}"), "faults.command_hold", 5, "must be finite");
  }
  SECTION("an unknown faults key is refused, not ignored") {
    require_error(at(200, "{lease: 1, hold: 0.2}"), "faults.hold", 5, "unknown key");
  }
}

TEST_CASE("an empty drones list, or not a list, is rejected", "[scenario][errors]") {
  require_error("name: t\nduration: 1\ndrones: []\n", "drones", 3, "at least one drone");
  require_error("name: t\nduration: 1\ndrones: {id: 1}\n", "drones", 3, "expected a list");
  require_error("name: t\nduration: 1\ndrones:\n  - 7\n", "drones[0]", 4, "expected a map");
}

TEST_CASE("a virtual drone with a start section is rejected", "[scenario][errors]") {
  require_error(two_drones("", "", "    kind: virtual\n"), "drones[1].start", 9, "a virtual drone has no start");
}

TEST_CASE("enumerations, name and actuator limits", "[scenario][errors]") {
  require_error(two_drones("", "    kind: ghost\n"), "drones[0].kind", 7, "'ghost' is not one of: flying, virtual");
  require_error(two_drones("feedforward: oracle\n"), "feedforward", 1, "is not one of: agent, full");
  require_error(edit(two_drones(), "name: t", "name: ''"), "name", 1, "must not be empty");
  require_error(edit(two_drones(), "name: t", "name: a/b"), "name", 1, "may contain only");
  require_error(two_drones("actuator_limits: {f_min: -0.1, f_max: 1, tau_max: 0.1}\n"), "actuator_limits.f_min", 1,
                "must be >= 0 N");
  require_error(two_drones("actuator_limits: {f_min: 1, f_max: 1, tau_max: 0.1}\n"), "actuator_limits.f_max", 1,
                "must be > f_min (1 N)");
  require_error(two_drones("actuator_limits: {f_max: 1, tau_max: 0}\n"), "actuator_limits.tau_max", 1,
                "must be > 0 N m");
}

TEST_CASE("YAML syntax errors and unreadable files", "[scenario][errors]") {
  try {
    load_scenario_string("name: t\nduration: 10\ndrones: [1, 2\nlinks: {}\n", kFile);
    FAIL("no error");
  } catch (const ScenarioError& e) {
    // yaml-cpp notices the unclosed flow sequence where the next key starts.
    CHECK(e.line == 4);
    CHECK(std::string(e.what()).find("YAML syntax error") != std::string::npos);
  }
  try {
    load_scenario_string("", kFile);
    FAIL("no error");
  } catch (const ScenarioError& e) {
    CHECK(std::string(e.what()).find("empty scenario") != std::string::npos);
  }
  const std::string missing = std::string(SWARMSIM_BINARY_DIR) + "/no/such/scenario.yaml";
  try {
    swarmsim::load_scenario_file(missing);
    FAIL("no error");
  } catch (const ScenarioError& e) {
    CHECK(e.file == missing);
    CHECK(e.line == 0);
    CHECK(std::string(e.what()).find("cannot read scenario file: No such file or directory") != std::string::npos);
  }
  CHECK_THROWS_AS(swarmsim::load_scenario_file(SWARMSIM_SOURCE_DIR), ScenarioError);
}

TEST_CASE("a bad id in links.overrides is reported at that override's own line and column", "[scenario][errors]") {
  // The file lists (2 -> 1) before (1 -> 9): in (from, to) order (1 -> 9) comes first, in the file second.
  const std::string links =
      "links:\n"                       // line 10
      "  overrides:\n"                 // 11
      "    - from: 2\n"                // 12
      "      to: 1\n"                  // 13
      "    - from: 1\n"                // 14
      "      to: 9\n";                 // 15: `9` at column 11
  const std::string yaml = two_drones() + links;
  require_error(yaml, "links.overrides[1].to", 15, "no drone with id 9 (link 1 -> 9)");
  try {
    load_scenario_string(yaml, kFile);
  } catch (const ScenarioError& e) {
    CHECK(std::string(e.what()).rfind(std::string(kFile) + ":15:11: links.overrides[1].to: ", 0) == 0);
  }
  // With (7 -> 1) first in the file and (1 -> 2) valid, the error is at the first override's `from` (line 12).
  require_error(edit(edit(yaml, "from: 2", "from: 7"), "to: 9", "to: 2"), "links.overrides[0].from", 12,
                "no drone with id 7 (link 7 -> 1)");
  // A virtual drone has no agent: the error is at the override, and names the drone's kind.
  require_error_all(edit(edit(yaml, "to: 9", "to: 2"), "    start: {position: [0.5, 0, 0]}\n", "    kind: virtual\n"),
                    "links.overrides[1].to", 15, {"drone 2 is virtual", "(see drones[1].kind at line 9)"});
}
