// The agent step with its `agents:` model (agent/agent_step.hpp): when each agent starts and its gate
// opens (derived by hand from the link delay, the start-up loss and the init times), motors off
// until then, the clock offset in what it sends, and compensation on what it uses.
#include <catch2/catch.hpp>

#include <cmath>
#include <optional>

#include "swarmsim/agent/agent_step.hpp"
#include "swarmsim/agent/compensation.hpp"
#include "swarmsim/core/formation.hpp"
#include "swarmsim/scenario/load.hpp"
#include "swarmsim/scenario/setup.hpp"

using namespace swarmsim;

namespace {

// Two drones on the ground that must swap sides (the crossing's layout); links: delay d, no jitter.
Scenario crossing(double delay_s) {
  Scenario s;
  s.name = "agent-model";
  s.duration_s = 3.0;
  s.formation.rho_f_W = Vec3(0, 0, -1.5);
  DroneSpec a, b;
  a.id = 1;
  a.p_r_F = Vec3(-0.5, 0, 0);
  a.initial.rho_W = Vec3(0.1375, -0.010, 0);
  b.id = 2;
  b.p_r_F = Vec3(0.5, 0, 0);
  b.initial.rho_W = Vec3(-0.1375, 0.010, 0);
  a.gains.k_avoid = b.gains.k_avoid = 0.5;
  s.drones = {a, b};
  s.links.default_link.delay_s = delay_s;
  return s;
}

struct Opened {
  std::optional<std::int64_t> tick[2];
  bool motors_off_before = true;  // f = 0, tau = 0 on every tick before the gate
  bool thrust_after = true;       // f > 0 from then on
};

// The inproc order of one tick for both agents, drones held at their start (on the ground).
Opened run(const Scenario& s, std::int64_t ticks) {
  validate_scenario(s);
  agent::AgentStep a(s, 0), b(s, 1);
  agent::AgentStep* step[2] = {&a, &b};
  Opened o;
  for (std::int64_t k = 0; k < ticks; ++k) {
    const double t = tick_time(s, k);
    ErrorState e[2];
    for (int i = 0; i < 2; ++i) e[i] = step[i]->error_state(s.drones[i].initial, t);
    a.receive(2, e[1], k, t);
    b.receive(1, e[0], k, t);
    for (int i = 0; i < 2; ++i) {
      const agent::ControlOutput c = step[i]->command(s.drones[i].initial, t, t);
      if (step[i]->enabled_since() && !o.tick[i]) {
        o.tick[i] = k;
        CHECK(*step[i]->enabled_since() == t);
      }
      if (!o.tick[i]) o.motors_off_before = o.motors_off_before && c.command.f_N == 0.0 && c.command.tau_B.isZero(0.0);
      else o.thrust_after = o.thrust_after && c.command.f_N > 0.0;
    }
  }
  return o;
}

}  // namespace

TEST_CASE("start and gate: the law runs from the first tick at which every neighbour has been heard") {
  // Delay 0.1 s (20 ticks). Drone 2's process starts at 0.5 s (tick 100): its first sample reaches
  // drone 1 at 0.6 s (tick 120). Drone 1 has sent since t = 0: drone 2 hears it at its own start.
  Scenario s = crossing(0.1);
  s.agents.default_agent.start.gate = true;
  AgentModel late = s.agents.default_agent;
  late.start.init_s = 0.5;
  s.agents.overrides[2] = late;
  const Opened o = run(s, 200);
  REQUIRE(o.tick[0]);
  REQUIRE(o.tick[1]);
  CHECK(*o.tick[0] == 120);
  CHECK(*o.tick[1] == 100);
  CHECK(o.motors_off_before);
  CHECK(o.thrust_after);

  SECTION("without a gate each starts at its init") {
    s.agents.default_agent.start.gate = false;
    s.agents.overrides[2].start.gate = false;
    const Opened u = run(s, 200);
    CHECK(*u.tick[0] == 0);
    CHECK(*u.tick[1] == 100);
  }
  SECTION("a start-up loss window delays the gate to the first sample through it") {
    // Best effort, every sample sent in [0, 1) s lost: the first one through is sent at 1.0 s (tick
    // 200) and read at 1.1 s (tick 220), by both.
    s.links.default_link.startup = {1.0, 1.0};
    const Opened w = run(s, 300);
    CHECK(*w.tick[0] == 220);
    CHECK(*w.tick[1] == 220);
    CHECK(w.motors_off_before);
  }
}

TEST_CASE("clock offset: what an agent sends is computed against its shifted reference") {
  Scenario s = crossing(0.0);
  s.formation.omega_f_F = Vec3(0, 0, 0.3);  // a rotating F: the reference depends on time
  s.agents.default_agent.start.clock_offset_s = 0.25;
  agent::AgentStep a(s, 0);
  const Formation F = formation_of(s);
  DroneState x = s.drones[0].initial;
  x.v_W = Vec3(0.1, 0.2, -0.3);
  for (double t : {0.0, 0.5, 2.0}) {
    const ErrorState got = a.error_state(x, t);
    const ErrorState want = error_state_of(F, 1, s.drones[0].p_r_F, x, t + 0.25);
    CHECK(got.p_e_F == want.p_e_F);
    CHECK(got.v_e_F == want.v_e_F);
    CHECK((got.p_e_F - error_state_of(F, 1, s.drones[0].p_r_F, x, t).p_e_F).norm() > 1e-3);
  }
}

TEST_CASE("compensation in the step: the reading carried forward by the age this agent measures") {
  // Delay 0.25 s; drone 1's clock is 0.04 s ahead of drone 2's. Drone 2 measures the age of drone
  // 1's samples as 0.25 - 0.04 = 0.21 s (stamp on 1's clock, now on its own); drone 1 measures 2's
  // as 0.29 s. Its command must be the law's with the neighbour carried forward by that age.
  for (Compensation mode : {Compensation::extrapolate, Compensation::model}) {
    Scenario s = crossing(0.25);
    s.links.default_link.stale = netem::StalePolicy::hold;
    s.agents.default_agent.compensation = mode;
    AgentModel ahead = s.agents.default_agent;
    ahead.start.clock_offset_s = 0.04;
    s.agents.overrides[1] = ahead;
    validate_scenario(s);
    agent::AgentStep a(s, 0), b(s, 1);
    DroneState x[2] = {s.drones[0].initial, s.drones[1].initial};
    x[0].v_W = Vec3(-0.3, 0.05, -0.2);  // states as given (the step does not integrate)
    x[1].v_W = Vec3(0.3, -0.05, -0.2);
    const std::int64_t K = 100;  // 0.5 s: real samples from tick 50 on
    for (std::int64_t k = 0; k <= K; ++k) {
      const double t = tick_time(s, k);
      const ErrorState e0 = a.error_state(x[0], t), e1 = b.error_state(x[1], t);
      a.receive(2, e1, k, t);
      b.receive(1, e0, k, t);
      if (k < K) {
        a.command(x[0], t, t);
        b.command(x[1], t, t);
        continue;
      }
      // What the links deliver at t (delay 0.25 s: the samples of tick K - 50, stamped t - 0.25).
      const double t_sent = tick_time(s, K - 50);
      const Formation F = formation_of(s);
      const ErrorState sent1 = error_state_of(F, 1, s.drones[0].p_r_F, x[0], t_sent + 0.04);
      const ErrorState sent2 = error_state_of(F, 2, s.drones[1].p_r_F, x[1], t_sent);
      const double age_b = (t - t_sent) + 0.0 - 0.04;   // drone 2 hears 1
      const double age_a = (t - t_sent) + 0.04 - 0.0;   // drone 1 hears 2
      const ErrorState seen1 = agent::compensate(sent1, age_b, mode, s.drones[0].gains, F.omega_f_F);
      const ErrorState seen2 = agent::compensate(sent2, age_a, mode, s.drones[1].gains, F.omega_f_F);
      agent::Controller ca(controller_config(s, s.drones[0])), cb(controller_config(s, s.drones[1]));
      // The step's controllers ran on earlier ticks (their feedforward difference): compare u_e,
      // the position law's output, which has no memory.
      const agent::NeighbourView v2{2, s.drones[1].p_r_F, seen2.p_e_F, seen2.v_e_F};
      const agent::NeighbourView v1{1, s.drones[0].p_r_F, seen1.p_e_F, seen1.v_e_F};
      const agent::ControlOutput got_a = a.command(x[0], t, t), got_b = b.command(x[1], t, t);
      const agent::ControlOutput want_a = ca.update(x[0], std::span(&v2, 1), t + 0.04);
      const agent::ControlOutput want_b = cb.update(x[1], std::span(&v1, 1), t);
      INFO("mode " << to_string(mode));
      CHECK(got_a.u_e == want_a.u_e);
      CHECK(got_b.u_e == want_b.u_e);
      CHECK(got_a.d_min == want_a.d_min);
      // and differs from the uncompensated reading
      const agent::NeighbourView raw{2, s.drones[1].p_r_F, sent2.p_e_F, sent2.v_e_F};
      CHECK((ca.update(x[0], std::span(&raw, 1), t + 0.04).u_e - got_a.u_e).norm() > 1e-6);
    }
  }
}
