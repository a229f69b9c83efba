// omega_d' for (3.125): the full-information oracle (Feedforward::full) against the derivative of
// omega_d along an actual two-drone closed loop, and the agent's backward difference against the
// oracle (first order in the tick).
#include <catch2/catch.hpp>
#include <array>
#include <cmath>
#include <vector>

#include "swarmsim/agent/controller.hpp"
#include "swarmsim/core/so3.hpp"
#include "swarmsim/plant/dynamics.hpp"

using namespace swarmsim;
using namespace swarmsim::agent;

namespace {

// Two drones that must pass each other (references swapped relative to their starts), formation
// turning slowly about its z axis, k_avoid = 0.5.
struct TwoDrones {
  std::array<ControllerConfig, 2> cfg;
  std::array<DroneState, 2> x;
  BodyParams body;

  explicit TwoDrones(double tick_s, Feedforward ff) {
    Formation F;
    F.rho_f_W = Vec3(0.0, 0.0, -1.5);
    F.omega_f_F = Vec3(0.0, 0.0, 0.3);
    const Vec3 p_r[2] = {Vec3(-0.5, 0.0, 0.0), Vec3(0.5, 0.0, 0.0)};
    const Vec3 start[2] = {Vec3(0.25, -0.06, 0.03), Vec3(-0.25, 0.05, -0.02)};
    for (int i = 0; i < 2; ++i) {
      cfg[i].id = i;
      cfg[i].p_r_F = p_r[i];
      cfg[i].gains = PositionGains{3.0, 1.0, 0.5};
      cfg[i].formation = F;
      cfg[i].tick_s = tick_s;
      cfg[i].feedforward = ff;
      x[i].rho_W = F.rho_f_W + start[i];
    }
  }

  // What agent i reads about j at time t, from j's true state (no channel).
  std::vector<NeighbourView> views(int i, const std::array<DroneState, 2>& s, double t) const {
    const int j = 1 - i;
    const ErrorState e = Controller(cfg[j]).error_state(s[j], t);
    return {NeighbourView{j, cfg[j].p_r_F, e.p_e_F, e.v_e_F}};
  }

  // j's true error rates (3.88) from the plant's own acceleration under thrust f_j, written here:
  // p_je' = -S p_je + v_je, v_je' = -S v_je + R_f^T (rho_jr'' - a_j), rho_jr'' = R_f S^2 p_jr.
  NeighbourRates rates_of(int j, const std::array<DroneState, 2>& s, double t, double f_j) const {
    const Formation& F = cfg[j].formation;
    const Mat3 S = skew(F.omega_f_F), R_f = F.R_f(t);
    const ErrorState e = Controller(cfg[j]).error_state(s[j], t);
    const Vec3 a_j = plant::free_flight_derivative(s[j], Command{f_j, Vec3::Zero()}, body).v_dot;
    return {-S * e.p_e_F + e.v_e_F, -S * e.v_e_F + R_f.transpose() * (R_f * S * S * cfg[j].p_r_F - a_j)};
  }
};

// Agent i's output at state s, time t, from a fresh controller (R_d, omega_d do not depend on the
// feedforward mode or on history).
ControlOutput target_at(const TwoDrones& sys, int i, const std::array<DroneState, 2>& s, double t) {
  ControllerConfig c = sys.cfg[i];
  c.feedforward = Feedforward::agent;
  Controller probe(c);
  return probe.update(s[i], sys.views(i, s, t), t);
}

struct Tick {
  double t;
  std::array<ControlOutput, 2> out;
};

// Runs the closed loop for T seconds: Controllers configured as in sys drive the plant; `shadow`
// controllers in the other mode see the same states. Calls probe(k, state, commands, driven tick).
template <class Probe>
void fly(TwoDrones& sys, double T, Feedforward shadow_mode, std::vector<Tick>& driven, std::vector<Tick>& shadow,
         Probe&& probe) {
  std::array<Controller, 2> ctrl{Controller(sys.cfg[0]), Controller(sys.cfg[1])};
  std::array<ControllerConfig, 2> sc = sys.cfg;
  for (auto& c : sc) c.feedforward = shadow_mode;
  std::array<Controller, 2> shadow_ctrl{Controller(sc[0]), Controller(sc[1])};
  const double tick = sys.cfg[0].tick_s;
  const int substeps = static_cast<int>(std::lround(tick / 5e-4));
  const int ticks = static_cast<int>(std::lround(T / tick));
  for (int k = 0; k < ticks; ++k) {
    const double t = k * tick;
    std::array<double, 2> f{};
    for (int i = 0; i < 2; ++i) f[i] = ctrl[i].thrust_preview(sys.x[i], sys.views(i, sys.x, t), t);
    Tick d{t, {}}, s{t, {}};
    for (int i = 0; i < 2; ++i) {
      const std::vector<NeighbourRates> r{sys.rates_of(1 - i, sys.x, t, f[1 - i])};
      d.out[i] = ctrl[i].update(sys.x[i], sys.views(i, sys.x, t), t, r);
      s.out[i] = shadow_ctrl[i].update(sys.x[i], sys.views(i, sys.x, t), t, r);
    }
    const std::array<Command, 2> u{d.out[0].command, d.out[1].command};
    probe(k, sys.x, u, d);
    driven.push_back(d);
    shadow.push_back(s);
    for (int n = 0; n < substeps; ++n)
      for (int i = 0; i < 2; ++i) sys.x[i] = plant::rk4_step(sys.x[i], u[i], tick / substeps, sys.body);
  }
}

}  // namespace

SCENARIO("omega_d is the rate of R_d, and the full-information omega_d' its derivative, along the closed loop", "[agent][feedforward]") {
  GIVEN("two drones crossing under Feedforward::full, 5 ms ticks, 0.5 ms plant steps") {
    TwoDrones sys(0.005, Feedforward::full);
    std::vector<Tick> driven, shadow;
    double worst = 0.0, scale = 0.0, worst_w = 0.0, scale_w = 0.0;
    const double delta = 1e-4;
    fly(sys, 1.5, Feedforward::agent, driven, shadow,
        [&](int k, const std::array<DroneState, 2>& x, const std::array<Command, 2>& u, const Tick& d) {
          if (k % 10 != 3) return;
          // Right-derivative at the tick (the held commands act from here on): one-sided five-point
          // stencil over the plant flown with the held commands, error delta^4 |w_d^(5)|/5 plus
          // roundoff ~ 10 eps |w_d| / delta (~ 1e-11 rad/s^2).
          for (int i = 0; i < 2; ++i) {
            std::array<Vec3, 5> w;
            std::array<Mat3, 5> R_d;
            for (int m = 0; m < 5; ++m) {
              std::array<DroneState, 2> y = x;
              for (int j = 0; j < 2; ++j) y[j] = plant::rk4_step(x[j], u[j], m * delta, sys.body);
              const ControlOutput o = target_at(sys, i, y, d.t + m * delta);
              w[m] = o.target.omega_d;
              R_d[m] = o.target.R_d;
            }
            const Vec3 num = (-25.0 * w[0] + 48.0 * w[1] - 36.0 * w[2] + 16.0 * w[3] - 3.0 * w[4]) / (12.0 * delta);
            worst = std::max(worst, (d.out[i].target.omega_d_dot - num).norm());
            scale = std::max(scale, num.norm());
            // And omega_d itself (3.119) is the rate of R_d(t) = (3.118) of f_d along the flight.
            const Mat3 R_d_dot =
                (-25.0 * R_d[0] + 48.0 * R_d[1] - 36.0 * R_d[2] + 16.0 * R_d[3] - 3.0 * R_d[4]) / (12.0 * delta);
            worst_w = std::max(worst_w, (vee(R_d[0].transpose() * R_d_dot) - d.out[i].target.omega_d).norm());
            scale_w = std::max(scale_w, d.out[i].target.omega_d.norm());
          }
        });
    THEN("they agree along the whole run") {
      for (const Tick& d : driven) REQUIRE(d.out[0].status == Status::ok);
      CHECK(scale > 0.1);  // omega_d really moves (rad/s^2)
      // The oracle's central difference (step 1e-5) errs 1e-10 |w_d'''|/6 plus the roundoff of w_d
      // (~1e3 eps relative through (3.110)-(3.119)) over 2e-5 s: 1e3 eps/2e-5 = 1.1e-8 relative.
      CHECK(worst < 3e-8 * scale);
      // R_d is O(1): the stencil's roundoff 10 eps/delta = 2e-11, truncation delta^4 |R_d^(5)|/5 nil.
      CHECK(scale_w > 0.05);
      CHECK(worst_w < 1e-9);
    }
  }
}

SCENARIO("The agent's backward-difference omega_d' is first order in the tick", "[agent][feedforward]") {
  GIVEN("the same crossing driven by Feedforward::full, agent-mode shadows seeing the same states") {
    // Backward difference over one tick T: (w(t) - w(t - T))/T = w'(t-) - T w''/2 + O(T^2), and w'
    // jumps at a tick by O(T) (the thrust changes by O(T) per tick): the error is O(T).
    auto max_error = [](double tick) {
      TwoDrones sys(tick, Feedforward::full);
      std::vector<Tick> driven, shadow;
      fly(sys, 1.0, Feedforward::agent, driven, shadow,
          [](int, const std::array<DroneState, 2>&, const std::array<Command, 2>&, const Tick&) {});
      double e = 0.0;
      for (std::size_t k = 0; k < driven.size(); ++k) {
        if (driven[k].t < 0.1) continue;  // the start-up transient (first tick has no history)
        for (int i = 0; i < 2; ++i)
          e = std::max(e, (shadow[k].out[i].target.omega_d_dot - driven[k].out[i].target.omega_d_dot).norm());
      }
      return e;
    };
    const double e5 = max_error(0.005), e25 = max_error(0.0025), e125 = max_error(0.00125);
    THEN("halving the tick roughly halves the error") {
      CHECK(e5 / e25 > 1.6);
      CHECK(e5 / e25 < 2.5);
      CHECK(e25 / e125 > 1.6);
      CHECK(e25 / e125 < 2.5);
    }
  }
}
