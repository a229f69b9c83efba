// The sanity monitor on frames built by hand: each check fires on its condition (with the value
// derived here, not read back), stays silent just inside it, and counts episodes and ticks.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "swarmsim/scenario/load.hpp"
#include "swarmsim/sim/sanity.hpp"

using namespace swarmsim;
using namespace swarmsim::sim;

namespace {

// One flying drone (id 1) hovering at 1 m, reference [0, 0, -1].
Scenario one_drone() {
  return load_scenario_string(
      "name: one\nduration: 1\ndrones:\n  - id: 1\n    reference: [0, 0, -1]\n    start: {position: [0, 0, -1]}\n", "t");
}

TickFrame frame(std::int64_t k, const DroneState& x, double f = 0.667, agent::Status st = agent::Status::ok) {
  TickFrame fr;
  fr.k = k;
  fr.t = 0.005 * static_cast<double>(k);
  DroneTick d;
  d.id = 1;
  d.x = x;
  d.u.f_N = f;
  d.status = st;
  fr.drones.push_back(d);
  return fr;
}

DroneState at(double z, double vz = 0.0) {
  DroneState x;
  x.rho_W = Vec3(0, 0, z);
  x.v_W = Vec3(0, 0, vz);
  return x;
}

nlohmann::json events_of(SanityMonitor& m) { return m.json()["events"]; }

}  // namespace

TEST_CASE("sanity: a hovering drone is sane", "[sanity]") {
  const Scenario s = one_drone();
  SanityMonitor m(s);
  for (int k = 0; k < 100; ++k) m.add(frame(k, at(-1.0)));
  CHECK(m.total() == 0);
}

TEST_CASE("sanity: a flip is a tilt beyond 90 deg, reported with its largest tilt", "[sanity]") {
  const Scenario s = one_drone();
  SanityMonitor m(s);
  DroneState x = at(-1.0);
  x.q_WB = Quat(Eigen::AngleAxisd(89.0 * M_PI / 180.0, Vec3::UnitX()));
  m.add(frame(0, x));  // 89 deg: not yet
  for (double deg : {91.0, 135.0, 120.0}) {
    x.q_WB = Quat(Eigen::AngleAxisd(deg * M_PI / 180.0, Vec3::UnitX()));
    m.add(frame(1, x));
  }
  const auto e = events_of(m);
  REQUIRE(e.size() == 1);
  CHECK(e[0]["event"] == "flip");
  CHECK(e[0]["ticks"] == 3);
  CHECK(e[0]["max_tilt_deg"].get<double>() == Approx(135.0).epsilon(1e-9));
}

TEST_CASE("sanity: thrust beyond the actuator limit, per episode", "[sanity]") {
  const Scenario s = one_drone();
  const double f_max = s.drones[0].body.max_thrust_N;
  CHECK(f_max == Approx(4 * 500 / 1530.73).epsilon(1e-4));  // the Mambo's: 4 motors x command limit / gain (MODELS.md)
  SanityMonitor m(s);
  m.add(frame(0, at(-1.0), f_max));         // at the limit: fine
  m.add(frame(1, at(-1.0), f_max * 1.01));  // episode 1
  m.add(frame(2, at(-1.0), 0.5));
  m.add(frame(3, at(-1.0), 2.0));  // episode 2
  const auto e = events_of(m);
  REQUIRE(e.size() == 2);
  CHECK(e[0]["max_thrust_N"].get<double>() == f_max * 1.01);
  CHECK(e[0]["limit_N"].get<double>() == f_max);
  CHECK(e[1]["t"].get<double>() == 0.015);
}

TEST_CASE("sanity: the ground: a strike above 0.5 m/s; any contact once airborne", "[sanity]") {
  const Scenario s = one_drone();
  SanityMonitor m(s);
  m.add(frame(0, at(-0.1, 0.4)));
  m.add(frame(1, at(0.0)));  // reached the ground at 0.4 m/s, after flying at 0.1 m: contact, no strike
  m.add(frame(2, at(-0.2, 0.0)));
  m.add(frame(3, at(-0.05, 2.0)));
  m.add(frame(4, at(0.0)));  // at 2 m/s: strike, and contact again
  const auto e = events_of(m);
  REQUIRE(e.size() == 3);
  CHECK(e[0]["event"] == "ground_contact");
  CHECK(e[1]["event"] == "ground_strike");
  CHECK(e[1]["speed_mps"].get<double>() == 2.0);
  CHECK(e[2]["event"] == "ground_contact");
}

TEST_CASE("sanity: a drone that starts on the ground and never took off touches it freely", "[sanity]") {
  const Scenario s = one_drone();
  SanityMonitor m(s);
  for (int k = 0; k < 10; ++k) m.add(frame(k, at(0.0)));
  m.add(frame(10, at(-0.04)));  // below the take-off altitude
  m.add(frame(11, at(0.0)));
  CHECK(m.total() == 0);
}

TEST_CASE("sanity: the arena is the box of starts and references plus 5 m", "[sanity]") {
  const Scenario s = one_drone();  // start and reference at [0, 0, -1]: box x in [-5, 5]
  SanityMonitor m(s);
  DroneState x = at(-1.0);
  x.rho_W.x() = 5.0;
  m.add(frame(0, x));
  x.rho_W.x() = 8.0;
  m.add(frame(1, x));
  const auto e = events_of(m);
  REQUIRE(e.size() == 1);
  CHECK(e[0]["event"] == "left_arena");
  CHECK(e[0]["max_distance_m"].get<double>() == Approx(3.0).epsilon(1e-12));
}

TEST_CASE("sanity: a non-finite state, and a controller status other than ok for 2 ticks or more", "[sanity]") {
  const Scenario s = one_drone();
  SanityMonitor m(s);
  m.add(frame(0, at(-1.0), 0.667, agent::Status::neighbour_coincident));  // one tick: tolerated
  m.add(frame(1, at(-1.0)));
  for (int k = 2; k < 5; ++k) m.add(frame(k, at(-1.0), 0.667, agent::Status::thrust_singular));
  DroneState bad = at(-1.0);
  bad.v_W.y() = std::numeric_limits<double>::quiet_NaN();
  m.add(frame(5, bad));
  const auto e = events_of(m);
  REQUIRE(e.size() == 2);
  CHECK(e[0]["event"] == "controller_degraded");
  CHECK(e[0]["status"] == "thrust_singular");
  CHECK(e[0]["ticks"] == 3);
  CHECK(e[0]["t"].get<double>() == Approx(0.010));
  CHECK(e[1]["event"] == "non_finite_state");
  CHECK(m.json()["counts"]["flip"] == 0);
}
