// The nodes' edge (node/include/swarmsim/node/edge.hpp), pure: which samples pass and why the others do not.
// Drones of crossing-k5-0.5: ids 1 and 2, both flying. The reasons are the rules the edge states, applied
// to samples built here by hand.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <limits>

#include "swarmsim/node/edge.hpp"
#include "swarmsim/scenario/load.hpp"

using namespace swarmsim;
using swarmsim::node::Edge;
using swarmsim::node::Reject;

namespace {

Scenario crossing() { return load_scenario_file(std::string(SWARMSIM_SOURCE_DIR) + "/scenarios/thesis/crossing-k5-0.5.yaml"); }

bus::TickRecordMsg record(std::int64_t k) {
  bus::TickRecordMsg r{.tick = k, .t = 0.005 * static_cast<double>(k), .drones = {}, .commands = {}, .applied = {}};
  for (int id : {1, 2}) {
    r.drones.push_back(bus::DroneStateMsg{.id = id, .rho = {1.0 * id, 0.5, -1.0}});
    r.commands.push_back(bus::CommandMsg{.id = id, .tick = k, .f = 0.8, .tau = {0, 1e-3, 0}, .p_e = {0.1, 0, 0}});
    r.applied.push_back(bus::ActuationMsg{.id = id, .f = 0.8, .tau = {0, 1e-3, 0}});
  }
  return r;
}

}  // namespace

TEST_CASE("edge: a tick record passes whole, or is refused for the first thing wrong in it", "[dds][edge]") {
  const Scenario s = crossing();
  Edge edge(s);
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(edge.pass(record(7), 7));
  CHECK(edge.pass(record(9), 7, 2));  // within `ahead`
  CHECK(edge.total() == 0);

  CHECK_FALSE(edge.pass(record(6), 7));
  CHECK(edge.count(Reject::stale) == 1);
  CHECK_FALSE(edge.pass(record(10), 7, 2));
  CHECK(edge.count(Reject::future) == 1);

  auto r = record(7);
  r.commands[1].tau[2] = inf;  // the commands in a record are checked as the plant checks them
  CHECK_FALSE(edge.pass(r, 7));
  CHECK(edge.count(Reject::non_finite) == 1);

  r = record(7);
  r.t = 0.005 * 6;  // not tick 7's time: no plant sends it
  CHECK_FALSE(edge.pass(r, 7));
  CHECK(edge.count(Reject::absurd) == 1);

  r = record(7);
  r.commands[0].tick = 8;  // a command answers its record's tick, no other
  CHECK_FALSE(edge.pass(r, 7, 5));
  CHECK(edge.count(Reject::future) == 2);

  r = record(7);
  r.drones[1].id = 3;  // no such drone
  CHECK_FALSE(edge.pass(r, 7));
  CHECK(edge.count(Reject::unknown_id) == 1);

  r = record(7);
  r.t = std::numeric_limits<double>::quiet_NaN();
  CHECK_FALSE(edge.pass(r, 7));
  CHECK(edge.count(Reject::non_finite) == 2);

  CHECK(edge.total() == 7);
  CHECK(edge.counts() == std::array<std::uint64_t, 5>{2, 1, 1, 1, 2});  // Reject order
}

TEST_CASE("edge: a record without commands (every agent lost) still needs sane states", "[dds][edge]") {
  const Scenario s = crossing();
  Edge edge(s);
  auto r = record(3);
  r.commands.clear();
  CHECK(edge.pass(r, 3));
  r.drones[0].q = {0.9, 0, 0, 0};
  CHECK_FALSE(edge.pass(r, 3));
  CHECK(edge.count(Reject::absurd) == 1);
}

TEST_CASE("edge: a diverged run's non-finite states and error states pass as data, as inproc records them",
          "[dds][edge]") {
  // inproc integrates and records whatever the dynamics give (a state that left physics is the sanity
  // monitor's non_finite_state); the nodes must carry the same states, or the two backends disagree.
  const Scenario s = crossing();
  Edge edge(s);
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  auto r = record(3);
  r.drones[0].rho = {nan, inf, -inf};
  r.drones[0].v = {nan, 0, 0};
  r.drones[0].q = {nan, nan, nan, nan};  // no unit test on a non-finite attitude
  r.drones[1].w = {0, -inf, 0};
  r.commands[0].p_e = {nan, nan, nan};  // the error state of a non-finite state
  r.commands[0].v_e = {inf, 0, 0};
  CHECK(edge.pass(r, 3));
  bus::SwarmStateMsg st{.tick = 3, .t = 0.005 * 3, .drones = r.drones};
  CHECK(edge.pass(st, 3));
  bus::ErrorStateMsg e{.id = 1, .seq = 3, .t_send = 0.005 * 3, .stamp_wall_ns = 0, .p_e = {nan, 0, 0}, .v_e = {0, inf, 0}};
  CHECK(edge.pass(e, 3));
  CHECK(edge.pass(r.commands[0], 3));
  CHECK(edge.total() == 0);
  // What a correct node never sends non-finite still does not pass: times, commanded and applied thrust and torque.
  e.t_send = nan;
  CHECK_FALSE(edge.pass(e, 3));
  auto c = r.commands[0];
  c.f = nan;
  CHECK_FALSE(edge.pass(c, 3));
  c = r.commands[0];
  c.tau[1] = -inf;
  CHECK_FALSE(edge.pass(c, 3));
  st.t = inf;
  CHECK_FALSE(edge.pass(st, 3));
  auto a = record(3);
  a.applied[0].f = nan;
  CHECK_FALSE(edge.pass(a, 3));
  CHECK(edge.count(Reject::non_finite) == 5);
  CHECK(edge.total() == 5);
}

TEST_CASE("edge: what the plant says it applied is checked like a command", "[dds][edge]") {
  const Scenario s = crossing();
  Edge edge(s);
  auto r = record(3);
  r.applied[1].tau[2] = std::numeric_limits<double>::infinity();
  CHECK_FALSE(edge.pass(r, 3));
  CHECK(edge.count(Reject::non_finite) == 1);
  r = record(3);
  r.applied[0].id = 9;
  CHECK_FALSE(edge.pass(r, 3));
  CHECK(edge.count(Reject::unknown_id) == 1);
  r = record(3);
  r.applied[0].f = 1e13;  // no actuator limits in this scenario: the plant applies what it was commanded
  CHECK(edge.pass(r, 3));
  CHECK(edge.pass(record(3), 3));
}

TEST_CASE("edge: any finite magnitude passes, as the in-process run would use it", "[dds][edge]") {
  const Scenario s = crossing();
  Edge edge(s);
  auto r = record(3);
  r.drones[0].rho = {2e12, -1e300, 0};  // far off, but a state the integrator can reach
  r.drones[0].v = {1e200, 0, 0};
  r.commands[1].f = 1e16;  // the unsaturated (3.132) near a collision
  r.commands[1].p_e = {-1e250, 0, 0};
  r.applied[1].f = 1e16;
  CHECK(edge.pass(r, 3));
  bus::ErrorStateMsg e{.id = 2, .seq = 3, .t_send = 0.005 * 3, .stamp_wall_ns = 0, .p_e = {1e300, 0, 0}, .v_e = {0, -1e300, 0}};
  CHECK(edge.pass(e, 3));
  CHECK(edge.total() == 0);
}

TEST_CASE("edge: absurd is what no correct node sends: a time not its tick's, a non-unit attitude", "[dds][edge]") {
  const Scenario s = crossing();
  Edge edge(s);
  bus::ErrorStateMsg e{.id = 1, .seq = 3, .t_send = 0.005 * 3, .stamp_wall_ns = 0, .p_e = {}, .v_e = {}};
  CHECK(edge.pass(e, 3));
  e.t_send = std::nextafter(e.t_send, 1.0);  // one ulp off tick_time(3)
  CHECK_FALSE(edge.pass(e, 3));
  CHECK(edge.count(Reject::absurd) == 1);

  auto r = record(3);
  r.drones[1].q = {1.0 + 2e-6, 0, 0, 0};  // beyond the tolerance of a renormalised q_WB
  CHECK_FALSE(edge.pass(r, 3));
  CHECK(edge.count(Reject::absurd) == 2);
  r.drones[1].q = {std::sqrt(0.5), 0, 0, std::sqrt(0.5) * (1 + 1e-12)};  // rounding of a unit q passes
  CHECK(edge.pass(r, 3));

  bus::SwarmStateMsg st{.tick = 4, .t = 0.005 * 4, .drones = record(4).drones};
  CHECK(edge.pass(st, 4));
  st.t = 0.0;
  CHECK_FALSE(edge.pass(st, 4));
  CHECK(edge.count(Reject::absurd) == 3);

  CHECK(edge.pass(bus::ClockMsg{.tick = -1, .t = -0.005}, 0));  // "nothing recorded yet"
  CHECK_FALSE(edge.pass(bus::ClockMsg{.tick = 2, .t = 0.0}, 5));
  CHECK_FALSE(edge.pass(bus::ClockMsg{.tick = -2, .t = -0.01}, 5));
  CHECK(edge.count(Reject::absurd) == 5);
}

TEST_CASE("edge: with actuator limits, an actuation the plant cannot apply is absurd; motors off is not", "[dds][edge]") {
  Scenario s = crossing();
  s.limits = ActuatorLimits{.enabled = true, .f_min_N = 0.1, .f_max_N = 1.2, .tau_max_Nm = 0.01};
  Edge edge(s);
  auto r = record(3);
  r.applied[0] = bus::ActuationMsg{.id = 1, .f = 1.2, .tau = {-0.01, 0.01, 0}};  // at the limits: saturate()'s output
  r.applied[1] = bus::ActuationMsg{.id = 2, .f = 0.0, .tau = {}};                // motors off after the hold
  CHECK(edge.pass(r, 3));
  r.applied[0].f = std::nextafter(1.2, 2.0);
  CHECK_FALSE(edge.pass(r, 3));
  r.applied[0].f = 0.05;  // below f_min and not motors off
  CHECK_FALSE(edge.pass(r, 3));
  r.applied[0] = bus::ActuationMsg{.id = 1, .f = 1.0, .tau = {0, 0, -0.0100001}};
  CHECK_FALSE(edge.pass(r, 3));
  CHECK(edge.count(Reject::absurd) == 3);
}

TEST_CASE("edge: a command status outside the controller's enum is absurd", "[dds][edge]") {
  const Scenario s = crossing();
  Edge edge(s);
  // agent::Status has 6 values, 0 (ok) .. 5 (state_invalid): both ends pass, one past either end does not.
  auto r = record(3);
  r.commands[0].status = 0;
  r.commands[1].status = 5;
  CHECK(edge.pass(r, 3));
  for (std::int32_t bad : {6, -1, std::numeric_limits<std::int32_t>::max(), std::numeric_limits<std::int32_t>::min()}) {
    r = record(3);
    r.commands[1].status = bad;
    CHECK_FALSE(edge.pass(r, 3));  // inside a record
    CHECK_FALSE(edge.pass(r.commands[1], 3));  // alone, as the plant takes it
  }
  CHECK(edge.count(Reject::absurd) == 8);
  CHECK(edge.total() == 8);
}

TEST_CASE("edge: only a flying drone's id passes, on every topic: not a virtual drone's, not an unknown one", "[dds][edge]") {
  // virtual-k5-0: drone 1 flies, drone 2 is virtual (fixed in space, no process of its own sends for it).
  const Scenario s = load_scenario_file(std::string(SWARMSIM_SOURCE_DIR) + "/scenarios/thesis/virtual-k5-0.yaml");
  REQUIRE(s.drones.size() == 2);
  REQUIRE(s.drones[0].id == 1);
  REQUIRE(s.drones[0].kind == DroneKind::flying);
  REQUIRE(s.drones[1].id == 2);
  REQUIRE(s.drones[1].kind == DroneKind::virtual_drone);
  const double t3 = tick_time(s, 3);
  for (std::int32_t id : {2, 3}) {  // virtual, then no such drone
    Edge edge(s);
    bus::ErrorStateMsg e{.id = 1, .seq = 3, .t_send = t3, .stamp_wall_ns = 0, .p_e = {}, .v_e = {}};
    CHECK(edge.pass(e, 3));
    e.id = id;
    CHECK_FALSE(edge.pass(e, 3));

    bus::CommandMsg c{.id = 1, .tick = 3, .f = 0.5};
    CHECK(edge.pass(c, 3));
    c.id = id;
    CHECK_FALSE(edge.pass(c, 3));

    bus::SwarmStateMsg st{.tick = 3, .t = t3, .drones = {bus::DroneStateMsg{.id = 1}}};
    CHECK(edge.pass(st, 3));
    st.drones.push_back(bus::DroneStateMsg{.id = id});
    CHECK_FALSE(edge.pass(st, 3));

    bus::TickRecordMsg r{.tick = 3, .t = t3, .drones = {bus::DroneStateMsg{.id = 1}},
                         .commands = {bus::CommandMsg{.id = 1, .tick = 3}}, .applied = {bus::ActuationMsg{.id = 1}}};
    CHECK(edge.pass(r, 3));
    auto bad = r;
    bad.drones[0].id = id;
    CHECK_FALSE(edge.pass(bad, 3));
    bad = r;
    bad.commands[0].id = id;
    CHECK_FALSE(edge.pass(bad, 3));
    bad = r;
    bad.applied[0].id = id;
    CHECK_FALSE(edge.pass(bad, 3));

    CHECK(edge.count(Reject::unknown_id) == 6);
    CHECK(edge.total() == 6);
  }
}
