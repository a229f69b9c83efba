// Key application: a swept gain reaches every flying drone, a swept link key every link.
#include <catch2/catch.hpp>

#include "sweep_fixtures.hpp"
#include "swarmsim/sim/inproc.hpp"
#include "swarmsim/sweep/grid.hpp"
#include "swarmsim/sweep/keys.hpp"

using namespace swarmsim;
using namespace swarmsim::sweep;
using Catch::Matchers::Contains;

SCENARIO("gain keys reach the controllers of the flying drones", "[sweep]") {
  GIVEN("the virtual-drone scenario (one flying drone, one virtual) plus a second flying drone") {
    Scenario s = sweep_test::thesis("virtual-k5-1");
    DroneSpec extra = s.drones.front();
    extra.id = 42;
    extra.p_r_F += Vec3(2, 0, 0);
    extra.initial.rho_W += Vec3(2, 0, 0);
    s.drones.push_back(extra);
    const auto virtual_k = [&] {
      for (const DroneSpec& d : s.drones)
        if (d.kind == DroneKind::virtual_drone) return d.gains.k_avoid;
      return -1.0;
    };
    const double k_virtual_before = virtual_k();
    WHEN("k_avoid = 0.75 is applied") {
      apply_key(s, "k_avoid", 0.75);
      THEN("every flying drone has it, the virtual one is untouched") {
        for (const DroneSpec& d : s.drones)
          if (d.kind == DroneKind::flying) CHECK(d.gains.k_avoid == 0.75);
        CHECK(virtual_k() == k_virtual_before);
      }
    }
    WHEN("kp and kv are applied") {
      apply_key(s, "kp", 4.5);
      apply_key(s, "kv", 2.25);
      THEN("every flying drone has them") {
        for (const DroneSpec& d : s.drones)
          if (d.kind == DroneKind::flying) CHECK((d.gains.kp == 4.5 && d.gains.kv == 2.25));
      }
    }
    WHEN("drones[42].k_avoid = 0.3 is applied") {
      const double k_first = s.drones.front().gains.k_avoid;
      apply_key(s, "drones[42].k_avoid", 0.3);
      THEN("only the drone with id 42 changes") {
        CHECK(s.drones.back().gains.k_avoid == 0.3);
        CHECK(s.drones.front().gains.k_avoid == k_first);
      }
    }
    THEN("an absent id, a virtual drone, an unknown gain are errors naming the key") {
      DroneId virtual_id = -1;
      for (const DroneSpec& d : s.drones)
        if (d.kind == DroneKind::virtual_drone) virtual_id = d.id;
      REQUIRE(virtual_id >= 0);
      const std::string vk = "drones[" + std::to_string(virtual_id) + "].k_avoid";
      CHECK_THROWS_WITH(apply_key(s, "drones[77].kp", 1), Contains("drones[77].kp: no drone with id 77"));
      CHECK_THROWS_WITH(apply_key(s, vk, 1), Contains(vk + ": drone " + std::to_string(virtual_id) + " is virtual"));
      CHECK_THROWS_WITH(apply_key(s, "drones[42].k_w", 1), Contains("unknown gain 'k_w'"));
      CHECK_THROWS_WITH(apply_key(s, "drones[x].kp", 1), Contains("'x' is not a drone id"));
    }
  }
}

SCENARIO("link keys reach the default link and every override", "[sweep]") {
  GIVEN("a crossing with thesis-tcp default and overrides for both directions") {
    Scenario s = sweep_test::short_tcp_crossing(2.0);
    s.drones.push_back(s.drones.front());  // a third drone: its links use the default
    s.drones.back().id = 3;
    s.drones.back().p_r_F = Vec3(0, 1, 0);
    s.drones.back().initial.rho_W = Vec3(0, 1, 0);
    WHEN("delay = 0.4 is applied") {
      apply_key(s, "delay", 0.4);
      THEN("every directed link's config has delay 0.4, its other fields unchanged") {
        for (const DroneSpec& a : s.drones)
          for (const DroneSpec& b : s.drones)
            if (a.id != b.id) CHECK(s.links.for_link(a.id, b.id).delay_s == 0.4);
        CHECK(s.links.overrides.at({2, 1}).mode == netem::Mode::best_effort);  // still thesis-udp
      }
      AND_THEN("every link of a run is at least 0.4 s late") {
        sim::InprocOptions opt;
        const auto links = sim::run_inproc(s, opt).links.json();
        REQUIRE(links.size() == 6);
        for (const auto& l : links) {
          INFO(l.dump());
          CHECK(l["delivered"].get<std::int64_t>() > 0);
          CHECK(l["latency_s"]["min"].get<double>() >= 0.4 - 1e-9);
        }
      }
    }
  }
}

TEST_CASE("duration and collision_radius are keys; unknown keys are errors", "[sweep]") {
  Scenario s = sweep_test::short_tcp_crossing(2.0);
  apply_key(s, "duration", 3.5);
  apply_key(s, "collision_radius", 0.05);
  CHECK(s.duration_s == 3.5);
  CHECK(s.collision_radius_m == 0.05);
  CHECK_THROWS_WITH(apply_key(s, "dely", 1), Contains("dely: unknown sweep key"));
  for (const std::string& k : key_names())
    if (k.find("[ID]") == std::string::npos && k.find("FROMtoTO") == std::string::npos)  // patterns, not keys
      CHECK_NOTHROW(apply_key(s, k, 0.01));
}
