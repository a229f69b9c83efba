// The metrics accumulator on frames built by hand: every tick counts, the last one too, and a pair
// that comes apart and closes in again has two collision episodes (docs/RESULTS.md, metrics.json).
#include <catch2/catch.hpp>

#include "swarmsim/scenario/load.hpp"
#include "swarmsim/sim/frame.hpp"
#include "swarmsim/sim/metrics.hpp"

using namespace swarmsim;
using namespace swarmsim::sim;

namespace {

// Two flying drones, collision radius 0.1 m: a collision below d_12 = 0.2 m.
Scenario pair() {
  return load_scenario_string("name: pair\nduration: 0.025\ncollision_radius: 0.1\ndrones:\n"
                              "  - id: 1\n    reference: [0, 0, -1]\n    start: {position: [0, 0, -1]}\n"
                              "  - id: 2\n    reference: [1, 0, -1]\n    start: {position: [1, 0, -1]}\n",
                              "t");
}

// Tick k with drone 2 at x = d (d_12 = d) and drone 1's position error p_e_x = err.
TickFrame frame(const Scenario& s, std::int64_t k, double d, double err = 0.0) {
  TickFrame f = empty_frame(s);
  f.k = k;
  f.t = 0.005 * static_cast<double>(k);
  f.drones[0].x.rho_W = Vec3(0, 0, -1);
  f.drones[1].x.rho_W = Vec3(d, 0, -1);
  f.drones[0].e.p_e_F = Vec3(err, 0, 0);
  return f;
}

}  // namespace

TEST_CASE("metrics: the last tick is in them: its closest approach, its collision, its final error", "[sim][metrics]") {
  const Scenario s = pair();
  MetricsAccumulator m(s);
  for (std::int64_t k = 0; k < 4; ++k) m.add(frame(s, k, 1.0, 0.5));
  m.add(frame(s, 4, 0.15, 0.25));  // the last tick: closest, colliding, drone 1's error halved
  const nlohmann::json j = m.finish(1.0);
  CHECK(j["ticks"] == 5);
  CHECK(j["min_distance"]["value"].get<double>() == 0.15);
  CHECK(j["min_distance"]["t"].get<double>() == 0.02);
  REQUIRE(j["collisions"].size() == 1);
  CHECK(j["collisions"][0]["t"].get<double>() == 0.02);
  CHECK(j["drones"][0]["final_p_e"][0].get<double>() == 0.25);
  // (4.15) over the 5 ticks: sqrt(4 x 0.25 + 0.0625) / Dt, Dt = 0.025 s.
  CHECK(j["drones"][0]["rms_modified"]["x"].get<double>() == Approx(std::sqrt(1.0625) / 0.025).epsilon(1e-12));
}

TEST_CASE("metrics: a pair that comes apart and closes in again has two collision episodes", "[sim][metrics]") {
  const Scenario s = pair();
  MetricsAccumulator m(s);
  m.add(frame(s, 0, 0.15));  // episode 1
  m.add(frame(s, 1, 0.12));  // still episode 1, closer
  m.add(frame(s, 2, 0.5));   // apart: it ended
  m.add(frame(s, 3, 0.18));  // episode 2
  m.add(frame(s, 4, 0.19));
  const nlohmann::json c = m.finish(1.0)["collisions"];
  REQUIRE(c.size() == 2);
  CHECK(c[0]["t"].get<double>() == 0.0);
  CHECK(c[0]["distance"].get<double>() == 0.12);
  CHECK(c[0]["t_min"].get<double>() == 0.005);
  CHECK(c[1]["t"].get<double>() == 0.015);
  CHECK(c[1]["distance"].get<double>() == 0.18);  // its own closest, not episode 1's
}
