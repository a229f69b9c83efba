// Defaults, conventions and scenario_to_yaml: load(to_yaml(s)) == s field by field; validate_scenario
// on scenarios built in code.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>

#include "scenario_compare.hpp"
#include "swarmsim/scenario/load.hpp"

using namespace swarmsim;

namespace {

const double kPi = 3.14159265358979323846;

// Every optional key set to a non-default value.
const char* const kEverything = R"(name: everything_1.0
duration: 12.5
control_rate: 250
plant_rate: 1500
collision_radius: 0.1
seed: 9223372036854775807
feedforward: full
actuator_limits: {f_min: 0.05, f_max: 1.2, tau_max: 0.004}
faults: {lease: 0.3, command_hold: 0.07}
formation:
  rho_f: [0.25, -0.5, -2]
  attitude_rpy: [0.1, -0.2, 2.5]
  omega_f: [0, 0, 0.3]
defaults:
  gains: {kp: 2, kv: 1.5, k_avoid: 0.7}
  attitude: {k_w: 25, k_R: 60, k_att: [1.2, 1.0, 0.8]}
  body: {mass: 0.1, inertia: [1e-4, 2e-4, 3e-4]}
drones:
  - id: 7
    reference: [1, 0, 0]
    start:
      position: [0.3, 0.2, -0.1]
      velocity: [0.1, -0.2, 0.3]
      attitude_rpy: [0.3, -1.2, -2.9]
      angular_velocity: [0.5, 0.6, -0.7]
    gains: {kp: 4}
  - id: 0
    kind: virtual
    reference: [-1, 0, 0]
    body: {inertia: [3e-4, 2e-4, 1e-4]}
  - id: 9999
    reference: [0, 1, 0.5]
    start: {position: [2, 2, 0]}
    attitude: {k_w: 31}
links:
  default: {preset: thesis-tcp, delay: 0.25, loss: 0.01, dropouts: [{at: 1, duration: 0.5}]}
  overrides:
    - {from: 7, to: 9999, preset: thesis-udp, jitter: {dist: uniform, a: 0, b: 0.02}}
    - {from: 9999, to: 7, mode: best_effort, burst: {p_good_to_bad: 0.01, p_bad_to_good: 0.2}, stale: hold}
)";

}  // namespace

SCENARIO("defaults apply in order: built-in, then defaults:, then the drone's own keys", "[scenario]") {
  GIVEN("a scenario that states nothing optional") {
    const Scenario s = load_scenario_string(
        "name: n\nduration: 3\ndrones:\n  - id: 1\n    reference: [0, 0, -1]\n    start: {position: [0, 0, 0]}\n", "m");
    THEN("the documented defaults hold") {
      CHECK(s.control_rate_hz == 200.0);
      CHECK(s.plant_rate_hz == 1000.0);
      CHECK(s.collision_radius_m == 0.09);
      CHECK(s.seed == 1u);
      CHECK(s.feedforward == Feedforward::agent);
      CHECK_FALSE(s.limits.enabled);
      CHECK(s.faults.lease_s == 0.5);  // docs/SCENARIO.md: lease 0.5 s, hold 0.1 s
      CHECK(s.faults.command_hold_s == 0.1);
      CHECK(s.formation.rho_f_W == Vec3::Zero());
      CHECK(s.formation.q_f0.coeffs() == Quat::Identity().coeffs());
      const DroneSpec& d = s.drones[0];
      CHECK(d.kind == DroneKind::flying);
      CHECK(d.gains.kp == 3.0);
      CHECK(d.gains.kv == 1.0);
      CHECK(d.gains.k_avoid == 0.0);
      CHECK(d.attitude.k_w == 30.0);  // (4.14)
      CHECK(d.attitude.k_R == 70.0);
      CHECK(d.attitude.k_att == Vec3(0.9, 1.0, 1.1));
      CHECK(d.body.mass_kg == 0.068);  // Mambo (thesis 4.1)
      CHECK(d.body.inertia_diag_kgm2 == Vec3(0.069e-3, 0.0775e-3, 0.150e-3));
      CHECK(d.initial.v_W == Vec3::Zero());
      CHECK(d.initial.w_B == Vec3::Zero());
      CHECK(d.initial.q_WB.coeffs() == Quat::Identity().coeffs());
    }
  }
  GIVEN("defaults: and per-drone overrides") {
    const Scenario s = load_scenario_string(kEverything, "m");
    THEN("a drone key overrides defaults:, which override the built-in values") {
      CHECK(s.drones[0].gains.kp == 4.0);
      CHECK(s.drones[0].gains.kv == 1.5);
      CHECK(s.drones[1].gains.kp == 2.0);
      CHECK(s.drones[2].attitude.k_w == 31.0);
      CHECK(s.drones[2].attitude.k_R == 60.0);
      CHECK(s.drones[1].body.mass_kg == 0.1);
      CHECK(s.drones[1].body.inertia_diag_kgm2 == Vec3(3e-4, 2e-4, 1e-4));
      CHECK(s.drones[2].body.inertia_diag_kgm2 == Vec3(1e-4, 2e-4, 3e-4));
      CHECK(s.limits.enabled);
      CHECK(s.faults.lease_s == 0.3);
      CHECK(s.faults.command_hold_s == 0.07);
      CHECK(s.feedforward == Feedforward::full);
      CHECK(s.seed == std::uint64_t(std::numeric_limits<std::int64_t>::max()));
    }
  }
}

SCENARIO("attitudes are R = Rz(yaw) Ry(pitch) Rx(roll), and a virtual drone sits at its reference", "[scenario]") {
  const Scenario s = load_scenario_string(kEverything, "m");
  const double r = 0.3, p = -1.2, y = -2.9;  // drones[0].start.attitude_rpy
  const Mat3 R = s.drones[0].initial.q_WB.toRotationMatrix();
  // ZYX Euler angles: the body x axis has heading y and elevation -p, the body z axis seen from W
  // has e3 component cos(r) cos(p), and R^T e3 (gravity direction in B) = [-sin p, sin r cos p, cos r cos p].
  CHECK((R.col(0) - Vec3(std::cos(y) * std::cos(p), std::sin(y) * std::cos(p), -std::sin(p))).norm() < 1e-15);
  CHECK((R.row(2).transpose() - Vec3(-std::sin(p), std::sin(r) * std::cos(p), std::cos(r) * std::cos(p))).norm() <
        1e-15);
  // Yaw only: Rz(pi/2) maps the F x axis to W y.
  const Scenario yawed = load_scenario_string(
      "name: n\nduration: 3\nformation: {rho_f: [1, 2, -3], attitude_rpy: [0, 0, 1.5707963267948966]}\n"
      "drones:\n  - id: 1\n    kind: virtual\n    reference: [2, 0, 0]\n",
      "m");
  CHECK((yawed.formation.q_f0 * Vec3::UnitX() - Vec3::UnitY()).norm() < 1e-15);
  // rho_f + Rz(pi/2) [2, 0, 0] = [1, 4, -3].
  CHECK((yawed.drones[0].initial.rho_W - Vec3(1, 4, -3)).norm() < 1e-15);
  CHECK(yawed.drones[0].kind == DroneKind::virtual_drone);
}

SCENARIO("scenario_to_yaml writes a scenario that loads back equal", "[scenario]") {
  GIVEN("a scenario with every key set away from its default") {
    const Scenario s = load_scenario_string(kEverything, "m");
    const std::string text = scenario_to_yaml(s);
    INFO(text);
    const Scenario back = load_scenario_string(text, "m");
    THEN("every field is equal") { require_equal(s, back); }
    THEN("writing it again gives the same text") { CHECK(scenario_to_yaml(back) == text); }
    THEN("every default is explicit: no defaults section, each drone states all its gains") {
      CHECK(text.find("defaults:") == std::string::npos);
      std::size_t count = 0;
      for (auto at = text.find("k_avoid:"); at != std::string::npos; at = text.find("k_avoid:", at + 1)) ++count;
      CHECK(count == s.drones.size());
    }
  }
  GIVEN("a scenario built in code at a pitch singularity (pitch = pi/2)") {
    Scenario s = load_scenario_string(
        "name: n\nduration: 3\ndrones:\n  - id: 1\n    reference: [0, 0, -1]\n    start: {position: [0, 0, 0]}\n", "m");
    s.drones[0].initial.q_WB = Quat(Eigen::AngleAxisd(0.7, Vec3::UnitZ()) * Eigen::AngleAxisd(kPi / 2, Vec3::UnitY()) *
                                    Eigen::AngleAxisd(0.2, Vec3::UnitX()));
    const Scenario back = load_scenario_string(scenario_to_yaml(s), "m");
    THEN("the attitude survives although roll and yaw are not separable there") { require_equal(s, back); }
  }
  GIVEN("an invalid scenario built in code") {
    Scenario s = load_scenario_string(kEverything, "m");
    s.drones[1].gains.kp = 0.0;
    THEN("nothing is written: a file that would not load is refused") {
      CHECK_THROWS_AS(scenario_to_yaml(s), ScenarioError);
    }
  }
}

SCENARIO("validate_scenario checks scenarios built in code", "[scenario]") {
  Scenario s = load_scenario_string(kEverything, "m");
  s.source_file.clear();
  REQUIRE_NOTHROW(validate_scenario(s));
  auto require_key = [](const Scenario& bad, const std::string& key, const std::string& reason) {
    try {
      validate_scenario(bad);
      FAIL("no error for " << key);
    } catch (const ScenarioError& e) {
      INFO(e.what());
      CHECK(e.key == key);
      CHECK(e.line == 0);
      CHECK(std::string(e.what()).find(reason) != std::string::npos);
    }
  };
  WHEN("a gain is NaN") {
    s.drones[2].gains.kv = std::numeric_limits<double>::quiet_NaN();
    THEN("it is named, never passed on") { require_key(s, "drones[2].gains.kv", "must be finite"); }
  }
  WHEN("a start velocity is infinite") {
    s.drones[0].initial.v_W.y() = std::numeric_limits<double>::infinity();
    THEN("it is named") { require_key(s, "drones[0].start.velocity", "must be finite"); }
  }
  WHEN("a start quaternion is not of unit norm") {
    s.drones[0].initial.q_WB.coeffs() *= 2.0;
    THEN("it is named") { require_key(s, "drones[0].start.attitude_rpy", "unit norm"); }
  }
  WHEN("two ids repeat") {
    s.drones[2].id = 7;
    THEN("the later entry is named with the earlier") { require_key(s, "drones[2].id", "(see drones[0].id)"); }
  }
  WHEN("the drones list is empty") {
    s.drones.clear();
    THEN("it is rejected") { require_key(s, "drones", "at least one drone"); }
  }
  WHEN("a virtual drone's unused initial state is garbage") {
    s.drones[1].initial.rho_W = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
    THEN("it does not matter: a virtual drone sits at its reference") { CHECK_NOTHROW(validate_scenario(s)); }
  }
  WHEN("the lease is NaN") {
    s.faults.lease_s = std::numeric_limits<double>::quiet_NaN();
    THEN("it is named (NaN is not in (0, 60])") { require_key(s, "faults.lease", "must be in (0, 60] s"); }
  }
  WHEN("the lease is shorter than 4 control periods (4 / 250 Hz = 0.016 s)") {
    s.faults.lease_s = 0.015;
    THEN("it is named") { require_key(s, "faults.lease", "at least 4 control periods (0.016 s at 250 Hz)"); }
  }
  WHEN("the command hold is infinite") {
    s.faults.command_hold_s = std::numeric_limits<double>::infinity();
    THEN("it is named") { require_key(s, "faults.command_hold", "must be finite"); }
  }
  WHEN("the seed does not fit a file's integer") {
    s.seed = std::uint64_t(std::numeric_limits<std::int64_t>::max()) + 1u;
    THEN("it is rejected") { require_key(s, "seed", "2^63 - 1"); }
  }
}

SCENARIO("an attitude is written so that it loads back to the same quaternion, bit for bit", "[scenario]") {
  GIVEN("a start attitude whose roll/pitch/yaw at 15 digits give another quaternion (yaw = pi/4)") {
    Scenario s = load_scenario_string(kEverything, "m");
    s.drones[0].initial.q_WB = Quat(Eigen::AngleAxisd(0.7853981633974483, Vec3::UnitZ()));
    const std::string yaml = scenario_to_yaml(s);
    THEN("it is written as attitude_q and reads back exactly") {
      CHECK(yaml.find("attitude_q: [") != std::string::npos);
      const Scenario back = load_scenario_string(yaml, "m");
      CHECK(back.drones[0].initial.q_WB.coeffs() == s.drones[0].initial.q_WB.coeffs());
      CHECK(back.formation.q_f0.coeffs() == s.formation.q_f0.coeffs());
      CHECK(scenario_to_yaml(back) == yaml);
    }
  }
  GIVEN("attitude_q and attitude_rpy together, or a q that is not a unit quaternion") {
    const std::string both =
        "name: n\nduration: 3\ndrones:\n  - id: 1\n    reference: [0, 0, -1]\n"
        "    start: {position: [0, 0, 0], attitude_rpy: [0, 0, 0], attitude_q: [1, 0, 0, 0]}\n";
    const std::string long_q =
        "name: n\nduration: 3\ndrones:\n  - id: 1\n    reference: [0, 0, -1]\n"
        "    start: {position: [0, 0, 0], attitude_q: [1, 0, 0, 0.1]}\n";
    THEN("each is refused, naming the key") {
      for (const auto& [yaml, reason] : {std::pair{both, "not both"}, std::pair{long_q, "unit quaternion"}}) {
        try {
          load_scenario_string(yaml, "m");
          FAIL("no error for " << reason);
        } catch (const ScenarioError& e) {
          INFO(e.what());
          CHECK(e.key == "drones[0].start.attitude_q");
          CHECK(std::string(e.what()).find(reason) != std::string::npos);
        }
      }
    }
  }
}

TEST_CASE("a file name with a line break stays inside the scenario-as-run's comment", "[scenario][hostile]") {
  // Written raw, the name's second line would be a `gusts:` key of the scenario as run (and of the
  // dds processes' copy, which they load from this text).
  const std::string name = "evil.yaml\ngusts: {force_sigma: 5, correlation_time: 1}\r\n# ";
  const Scenario s = load_scenario_string(kEverything, name);
  REQUIRE(s.source_file == name);
  const std::string text = scenario_to_yaml(s);
  CHECK(text.find("\ngusts:") == std::string::npos);
  CHECK(text.find("# Read from: evil.yaml\\ngusts: {force_sigma: 5, correlation_time: 1}\\x0d\\n# \n") !=
        std::string::npos);
  CHECK_FALSE(load_scenario_string(text, "as-run").gusts.enabled);
}
