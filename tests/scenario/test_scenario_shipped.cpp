// Every scenario under scenarios/ validates and round-trips; the thesis files hold the thesis's values.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <string>

#include "scenario_compare.hpp"
#include "swarmsim/scenario/load.hpp"

using namespace swarmsim;
namespace fs = std::filesystem;

namespace {

std::map<std::string, Scenario> load_all_shipped() {
  std::map<std::string, Scenario> out;
  for (const auto& e : fs::recursive_directory_iterator(fs::path(SWARMSIM_SOURCE_DIR) / "scenarios"))
    if (e.is_regular_file() && e.path().extension() == ".yaml") {
      INFO(e.path());
      // scenarios/experiment/ holds the thesis's experiments under the thesis files' names: "experiment/NAME"
      const bool experiment = e.path().parent_path().filename() == "experiment";
      out.emplace((experiment ? "experiment/" : "") + e.path().stem().string(), load_scenario_file(e.path().string()));
    }
  return out;
}

void check_thesis_gains(const Scenario& s) {
  for (const DroneSpec& d : s.drones) {
    CHECK(d.gains.kp == 3.0);  // k1 = 3 k2 = k3 = 3 k4 = 3
    CHECK(d.gains.kv == 1.0);
    CHECK(d.attitude.k_w == 30.0);  // (4.14)
    CHECK(d.attitude.k_R == 70.0);
    CHECK(d.attitude.k_att == Vec3(0.9, 1.0, 1.1));
    CHECK(d.body.mass_kg == 0.068);
  }
}

}  // namespace

TEST_CASE("every shipped scenario loads, validates and round-trips through scenario_to_yaml", "[scenario]") {
  const auto all = load_all_shipped();
  for (const char* name : {"step-single", "virtual-k5-0", "virtual-k5-1", "crossing-k5-0", "crossing-k5-0.5",
                           "swap8-k0", "swap8-kavoid"})
    CHECK(all.count(name) == 1);
  for (const auto& [stem, s] : all) {
    INFO(stem);
    CHECK(s.name == fs::path(stem).filename().string());  // the file is named after its scenario
    const std::string as_run = scenario_to_yaml(s);
    const Scenario back = load_scenario_string(as_run, s.source_file);
    require_equal(s, back);
    CHECK(scenario_to_yaml(back) == as_run);  // the scenario as run, read and written again, is the same text
  }
}

TEST_CASE("the thesis scenarios state the thesis's set-ups (chapter 4)", "[scenario]") {
  const auto all = load_all_shipped();
  const Vec3 up15(0, 0, -1.5);  // 1.5 m altitude in NED
  SECTION("§4.2.2 step: one drone to [1, 0, 1.5 alt], 0.01 m y offset, Delta t of Table 4.1") {
    const Scenario& s = all.at("step-single");
    REQUIRE(s.drones.size() == 1);
    CHECK(s.duration_s == 27.995);
    CHECK(s.drones[0].p_r_F == Vec3(1, 0, -1.5));
    CHECK(s.drones[0].initial.rho_W == Vec3(0, 0.01, 0));
    CHECK(s.drones[0].gains.k_avoid == 0.0);
    check_thesis_gains(s);
  }
  SECTION("§4.2.2 virtual drone at [0, 0, 1 alt], k5 = 0 and k5 = 1 on the real drone only") {
    for (const auto& [name, k5, dt] : {std::tuple{"virtual-k5-0", 0.0, 17.055}, std::tuple{"virtual-k5-1", 1.0, 22.73}}) {
      INFO(name);
      const Scenario& s = all.at(name);
      REQUIRE(s.drones.size() == 2);
      CHECK(s.duration_s == dt);
      CHECK(s.drones[0].kind == DroneKind::flying);
      CHECK(s.drones[0].gains.k_avoid == k5);
      CHECK(s.drones[1].kind == DroneKind::virtual_drone);
      CHECK(s.drones[1].gains.k_avoid == 0.0);
      CHECK(s.drones[1].p_r_F == Vec3(0, 0, -1));
      CHECK(s.formation.rho_f_W == Vec3::Zero());
      check_thesis_gains(s);
    }
  }
  SECTION("§4.3 crossing: d_12(0) = 0.2757 m, the thesis's min d_12 with k5 = 0.5") {
    for (const auto& [name, k5] : {std::pair{"crossing-k5-0", 0.0}, std::pair{"crossing-k5-0.5", 0.5}}) {
      INFO(name);
      const Scenario& s = all.at(name);
      REQUIRE(s.drones.size() == 2);
      CHECK(s.duration_s == 26.49);
      CHECK(s.formation.rho_f_W == up15);
      CHECK(s.drones[0].p_r_F == -s.drones[1].p_r_F);
      CHECK(s.drones[0].p_r_F == Vec3(-0.5, 0, 0));
      CHECK(s.drones[0].initial.rho_W == -s.drones[1].initial.rho_W);
      CHECK((s.drones[0].initial.rho_W - s.drones[1].initial.rho_W).norm() == Approx(0.2757).margin(5e-5));
      for (const DroneSpec& d : s.drones) CHECK(d.gains.k_avoid == k5);
      check_thesis_gains(s);
    }
  }
  SECTION("swap8: 8 drones on the ground on a 1 m circle, references antipodal, 1 mm tangential offsets") {
    for (const auto& [name, k] : {std::pair{"swap8-k0", 0.0}, std::pair{"swap8-kavoid", 0.3}}) {
      INFO(name);
      const Scenario& s = all.at(name);
      REQUIRE(s.drones.size() == 8);
      CHECK(s.duration_s == 20.0);
      CHECK(s.formation.rho_f_W == up15);
      for (int i = 0; i < 8; ++i) {
        INFO("i = " << i);
        const DroneSpec& d = s.drones[i];
        const double a = 2.0 * M_PI * i / 8.0;
        const double sgn = i % 2 ? 1.0 : -1.0;
        CHECK(d.id == i + 1);
        CHECK(d.gains.k_avoid == k);
        // The files print 12 decimals: 5e-13 m rounding.
        const Vec3 start = Vec3(std::cos(a), std::sin(a), 0) + sgn * 0.001 * Vec3(-std::sin(a), std::cos(a), 0);
        CHECK((d.initial.rho_W - start).norm() < 1e-12);
        CHECK((d.p_r_F - Vec3(std::cos(a + M_PI), std::sin(a + M_PI), 0)).norm() < 1e-12);
      }
      check_thesis_gains(s);
    }
  }
}
