// The chapter-4 scenarios show what the thesis says they show (facts of the law, not our numbers).
#include <catch2/catch.hpp>

#include "swarmsim/scenario/load.hpp"
#include "swarmsim/sim/inproc.hpp"

using namespace swarmsim;

namespace {
nlohmann::json run(const std::string& name) {
  const Scenario s =
      load_scenario_file(std::string(SWARMSIM_SOURCE_DIR) + "/scenarios/thesis/" + name + ".yaml");
  sim::InprocOptions opt;
  return sim::run_inproc(s, opt).metrics;
}
}  // namespace

TEST_CASE("single drone step: the cascade (3.143) converges to the reference", "[sim][thesis]") {
  const auto m = run("step-single");
  // Closed loop linearised at hover: s^2 + kv s + kp (3.108a) with kp = 3, kv = 1 has real part
  // -0.5, so after 28 s an initial 1.5 m error has decayed by e^-14: below 1e-5 m.
  CHECK(m["drones"][0]["final_position_error"].get<double>() < 1e-5);
  CHECK(m["collisions"].empty());
}

TEST_CASE("crossing: k5 = 0 collides, k5 = 0.5 never gets closer than the start (thesis 4.3)",
          "[sim][thesis]") {
  const auto m0 = run("crossing-k5-0");
  CHECK(m0["min_distance"]["value"].get<double>() < 0.18);
  CHECK_FALSE(m0["collisions"].empty());
  const auto m5 = run("crossing-k5-0.5");
  const double d0 = 2.0 * std::hypot(0.1375, 0.010);  // d_12(0)
  CHECK(m5["min_distance"]["value"].get<double>() == Approx(d0).margin(1e-12));
  CHECK(m5["min_distance"]["t"].get<double>() == 0.0);
  CHECK(m5["collisions"].empty());
}

TEST_CASE("virtual drone: min d_12 within 10% of the thesis for k5 = 0 and k5 = 1 (thesis 4.2.2)",
          "[sim][thesis]") {
  // Thesis simulation (Table 4.3 runs, scenario comments): 0.3360 m with k5 = 0, 0.4629 m with k5 = 1.
  // Band: docs/VALIDATION.md calls a difference "large" beyond 10% either way and reports neither row as large.
  const double t0 = 0.3360, t1 = 0.4629;
  const auto m0 = run("virtual-k5-0");
  const auto m1 = run("virtual-k5-1");
  const double d0 = m0["min_distance"]["value"].get<double>();
  const double d1 = m1["min_distance"]["value"].get<double>();
  WARN("virtual drone: min d_12 " << d0 << " m (k5 = 0), " << d1 << " m (k5 = 1); ours/thesis " << d0 / t0
                                  << ", " << d1 / t1);
  CHECK(d0 >= 0.9 * t0);
  CHECK(d0 <= 1.1 * t0);
  CHECK(d1 >= 0.9 * t1);
  CHECK(d1 <= 1.1 * t1);
  // The widening by k5 = 1 as a ratio: the thesis's 0.4629 / 0.3360 = 1.378, within the same 10%.
  CHECK(d1 / d0 == Approx(t1 / t0).epsilon(0.10));
  // Both pass the virtual drone without touching it: d > 2 r = 0.18 m.
  CHECK(m0["collisions"].empty());
  CHECK(m1["collisions"].empty());
}

TEST_CASE("8-drone antipodal swap: the repulsion removes every collision", "[sim]") {
  const auto m0 = run("swap8-k0");
  const auto m1 = run("swap8-kavoid");
  WARN("swap8: min d " << m0["min_distance"]["value"].get<double>() << " m with k_avoid = 0, "
                       << m1["min_distance"]["value"].get<double>() << " m with k_avoid > 0");
  CHECK_FALSE(m0["collisions"].empty());
  CHECK(m1["collisions"].empty());
}
