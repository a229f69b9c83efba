// One agent's Controller: hover, the signs of (3.81) and (3.132), singular inputs, configuration checks.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "swarmsim/agent/controller.hpp"
#include "swarmsim/core/so3.hpp"
#include "swarmsim/plant/dynamics.hpp"

using namespace swarmsim;
using namespace swarmsim::agent;

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

ControllerConfig hover_config(double k_avoid = 0.0) {
  ControllerConfig cfg;
  cfg.id = 1;
  cfg.p_r_F = Vec3(-0.5, 0.0, 0.0);
  cfg.gains = PositionGains{3.0, 1.0, k_avoid};
  cfg.formation.rho_f_W = Vec3(0.0, 0.0, -1.5);  // 1.5 m altitude, F level, not turning
  return cfg;
}

DroneState at(const Vec3& rho_W) {
  DroneState x;
  x.rho_W = rho_W;
  return x;
}

// The acceleration the command asks for once the attitude is R_r R_d: g e3 - (f/m) R_r f_d (3.76b, W form).
Vec3 commanded_acceleration(const ControlOutput& out, const BodyParams& body) {
  return kGravity * e3 - (out.command.f_N / body.mass_kg) * (out.target.R_r * out.f_d);
}

bool finite(const ControlOutput& out) {
  return std::isfinite(out.command.f_N) && out.command.tau_B.allFinite() && out.u_e.allFinite() &&
         out.target.omega_d.allFinite() && out.target.omega_d_dot.allFinite();
}

}  // namespace

SCENARIO("A single drone hovering at its reference gets m g and no torque", "[agent][controller]") {
  GIVEN("the drone at rho_r, level, at rest, no neighbours") {
    Controller c(hover_config());
    const Vec3 rho_r = Vec3(0.0, 0.0, -1.5) + Vec3(-0.5, 0.0, 0.0);
    THEN("f = m g, tau = 0, status ok, tick after tick") {
      for (int k = 0; k < 5; ++k) {
        const ControlOutput out = c.update(at(rho_r), {}, 0.005 * k);
        CHECK(out.status == Status::ok);
        CHECK(out.command.f_N == Approx(c.config().body.mass_kg * kGravity).epsilon(4.0 * kEps));
        CHECK(out.command.tau_B.norm() == 0.0);
        CHECK(out.u_e.norm() == 0.0);
        CHECK(out.f_d == e3);
      }
    }
  }
}

SCENARIO("error_state (3.81) and the virtual input have the signs of the thesis", "[agent][controller]") {
  const BodyParams body;
  Controller c(hover_config());
  const Vec3 rho_r = Vec3(-0.5, 0.0, -1.5);
  GIVEN("a drone 0.2 m below its reference (NED: larger z)") {
    const DroneState x = at(rho_r + Vec3(0.0, 0.0, 0.2));
    THEN("p_e,z = rho_r,z - rho_z = -0.2 < 0, and the thrust exceeds m g to climb") {
      const ErrorState e = c.error_state(x, 0.0);
      CHECK(e.p_e_F.z() == Approx(-0.2).margin(1e-15));
      CHECK(e.p_e_F.head<2>().norm() == 0.0);
      const ControlOutput out = c.update(x, {}, 0.0);
      CHECK(out.command.f_N == Approx(body.mass_kg * (kGravity + 3.0 * 0.2)).epsilon(1e-14));  // (3.110)
      CHECK(commanded_acceleration(out, body).z() < 0.0);  // up in NED
    }
  }
  GIVEN("a drone 0.3 m behind (-x) its reference, moving away at 0.1 m/s") {
    DroneState x = at(rho_r + Vec3(-0.3, 0.0, 0.0));
    x.v_W = Vec3(-0.1, 0.0, 0.0);
    THEN("p_e = (0.3, 0, 0), v_e = (0.1, 0, 0), and the commanded acceleration is -u_e (3.88b)") {
      const ErrorState e = c.error_state(x, 0.0);
      CHECK((e.p_e_F - Vec3(0.3, 0.0, 0.0)).norm() < 1e-15);
      CHECK((e.v_e_F - Vec3(0.1, 0.0, 0.0)).norm() < 1e-15);
      const ControlOutput out = c.update(x, {}, 0.0);
      const Vec3 u_expected = -3.0 * Vec3(0.3, 0.0, 0.0) - 1.0 * Vec3(0.1, 0.0, 0.0);  // (3.132), no neighbours
      CHECK((out.u_e - u_expected).norm() < 1e-14);
      // g e3 - (f/m) R_r f_d = g e3 - (f_r e3 + m u_e)/m = -u_e (3.110)-(3.112) with R_r = R_f = I.
      CHECK((commanded_acceleration(out, body) + u_expected).norm() < 1e-13);
      CHECK(commanded_acceleration(out, body).x() > 0.0);  // towards the reference
    }
  }
}

SCENARIO("The k_avoid term pushes a drone away from a neighbour closer than its reference distance",
         "[agent][controller]") {
  GIVEN("drone i at its reference, neighbour j 0.3 m away on the +x side (d_ijr = 1 m), k_avoid = 0.5") {
    const BodyParams body;
    Controller c(hover_config(0.5));
    const Vec3 rho_i = Vec3(-0.5, 0.0, -1.5), rho_j = Vec3(-0.2, 0.0, -1.5);
    const NeighbourView nb{2, Vec3(0.5, 0.0, 0.0), Vec3(0.5, 0.0, 0.0) - (rho_j - Vec3(0.0, 0.0, -1.5)), Vec3::Zero()};
    const std::vector<NeighbourView> nbrs{nb};
    THEN("the commanded acceleration is k5 (d_r - d)/(d_r d^4) (rho_i - rho_j): away from j") {
      const ControlOutput out = c.update(at(rho_i), nbrs, 0.0);
      CHECK(out.status == Status::ok);
      CHECK(out.d_min == Approx(0.3).epsilon(1e-14));
      const double d = 0.3, d_r = 1.0;
      const Vec3 expected = 0.5 * (d_r - d) / (d_r * std::pow(d, 4)) * (rho_i - rho_j);
      const Vec3 a = commanded_acceleration(out, body);
      CHECK((a - expected).norm() < 1e-12 * expected.norm());
      CHECK(a.dot(rho_i - rho_j) > 0.0);
    }
  }
}

SCENARIO("Singular inputs give a typed status and a finite command", "[agent][controller][singular]") {
  const BodyParams body;
  const double hover = body.mass_kg * kGravity;
  const Vec3 rho_i(-0.5, 0.0, -1.5);
  GIVEN("a huge downward demand: the drone 8.5 m above its reference (u_e,z = -25.5 < -g)") {
    Controller c(hover_config());
    const ControlOutput out = c.update(at(Vec3(-0.5, 0.0, -10.0)), {}, 0.0);
    THEN("thrust_singular (f_3d = -1), hover thrust, finite torque") {
      CHECK(out.status == Status::thrust_singular);
      CHECK(finite(out));
      CHECK(out.command.f_N == Approx(hover).epsilon(4.0 * kEps));
    }
  }
  GIVEN("a neighbour approaching d_ij = 0 (k_avoid = 0.5)") {
    for (const double d : {1e-3, 1e-5, 1e-7, 0.0}) {
      Controller c(hover_config(0.5));
      // j sits d away on +y; its reference is 1 m away on +x.
      const Vec3 p_jr(0.5, 0.0, 0.0), rho_j = rho_i + Vec3(0.0, d, 0.0);
      const std::vector<NeighbourView> nbrs{{2, p_jr, p_jr - (rho_j - Vec3(0.0, 0.0, -1.5)), Vec3::Zero()}};
      const ControlOutput out = c.update(at(rho_i), nbrs, 0.0);
      THEN("d = " << d << ": finite, and neighbour_coincident below 1e-6 m") {
        CHECK(finite(out));
        if (d < kCoincidentDistance) {
          CHECK(out.status == Status::neighbour_coincident);
          CHECK(out.neighbours_dropped == 1);
          CHECK(out.command.f_N == Approx(hover).epsilon(4.0 * kEps));  // the term is left out
        }
      }
    }
  }
  GIVEN("a neighbour whose reference coincides with ours (d_ijr = 0) and k_avoid > 0") {
    Controller c(hover_config(0.5));
    const std::vector<NeighbourView> nbrs{{2, Vec3(-0.5, 0.0, 0.0), Vec3(0.0, 0.3, 0.0), Vec3::Zero()}};
    const ControlOutput out = c.update(at(rho_i), nbrs, 0.0);
    THEN("reference_coincident and a finite command") {
      CHECK(out.status == Status::reference_coincident);
      CHECK(out.neighbours_dropped == 1);
      CHECK(finite(out));
    }
  }
  GIVEN("NaN in one of two neighbours") {
    Controller c(hover_config(0.5)), clean(hover_config(0.5));
    const NeighbourView good{2, Vec3(0.5, 0.0, 0.0), Vec3(0.4, 0.1, 0.0), Vec3(0.1, 0.0, 0.0)};
    const NeighbourView bad{3, Vec3(0.0, 1.0, 0.0), Vec3(kNaN, 0.0, 0.0), Vec3::Zero()};
    const DroneState x = at(rho_i + Vec3(0.05, -0.02, 0.01));
    const ControlOutput out = c.update(x, std::vector<NeighbourView>{good, bad}, 0.0);
    const ControlOutput ref = clean.update(x, std::vector<NeighbourView>{good}, 0.0);
    THEN("neighbour_invalid, that neighbour left out, the rest of the law applied") {
      CHECK(out.status == Status::neighbour_invalid);
      CHECK(out.neighbours_dropped == 1);
      CHECK(finite(out));
      CHECK(out.command.f_N == ref.command.f_N);
      CHECK(out.command.tau_B == ref.command.tau_B);
    }
  }
  GIVEN("NaN in the drone's own state, or in the time") {
    Controller c(hover_config(0.5));
    DroneState bad_v = at(rho_i);
    bad_v.v_W.y() = kNaN;
    DroneState bad_q = at(rho_i);
    bad_q.q_WB.coeffs() << kNaN, 0.0, 0.0, 1.0;
    const ControlOutput outs[] = {c.update(bad_v, {}, 0.0), c.update(bad_q, {}, 0.0), c.update(at(rho_i), {}, kNaN)};
    const char* what[] = {"NaN velocity", "NaN quaternion", "NaN time"};
    for (int k = 0; k < 3; ++k) {
      const ControlOutput& out = outs[k];
      THEN(what[k] << ": state_invalid, hover thrust, zero torque") {
        CHECK(out.status == Status::state_invalid);
        CHECK(out.command.f_N == Approx(hover).epsilon(4.0 * kEps));
        CHECK(out.command.tau_B == Vec3::Zero());
      }
    }
  }
}

SCENARIO("The Controller validates its configuration", "[agent][controller]") {
  auto throws = [](auto mutate) {
    ControllerConfig cfg = hover_config(0.5);
    mutate(cfg);
    try {
      Controller c(cfg);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what()).size() > 0;
    }
    return false;
  };
  CHECK_FALSE(throws([](ControllerConfig&) {}));
  CHECK(throws([](ControllerConfig& c) { c.gains.kp = 0.0; }));
  CHECK(throws([](ControllerConfig& c) { c.gains.kp = -1.0; }));
  CHECK(throws([](ControllerConfig& c) { c.gains.kp = kNaN; }));
  CHECK(throws([](ControllerConfig& c) { c.gains.kv = 0.0; }));
  CHECK(throws([](ControllerConfig& c) { c.gains.k_avoid = -0.1; }));
  CHECK(throws([](ControllerConfig& c) { c.attitude.k_att = Vec3(1.0, 1.0, 1.1); }));
  CHECK(throws([](ControllerConfig& c) { c.attitude.k_att = Vec3(0.9, 1.1, 1.1); }));
  CHECK(throws([](ControllerConfig& c) { c.attitude.k_att = Vec3(0.9, 1.0, 0.9); }));
  CHECK(throws([](ControllerConfig& c) { c.attitude.k_att = Vec3(-0.9, 1.0, 1.1); }));
  CHECK(throws([](ControllerConfig& c) { c.attitude.k_w = 0.0; }));
  CHECK(throws([](ControllerConfig& c) { c.attitude.k_R = -70.0; }));
  CHECK(throws([](ControllerConfig& c) { c.body.mass_kg = 0.0; }));
  CHECK(throws([](ControllerConfig& c) { c.body.inertia_diag_kgm2.z() = 0.0; }));
  CHECK(throws([](ControllerConfig& c) { c.tick_s = 0.0; }));
  CHECK(throws([](ControllerConfig& c) { c.p_r_F.x() = kNaN; }));
}

SCENARIO("error_state (3.81) in a rotating formation obeys (3.88)", "[agent][controller]") {
  GIVEN("a turning, tilted formation and a drone in uniform motion rho(t) = rho0 + v t") {
    ControllerConfig cfg = hover_config();
    cfg.formation.R_f0 = Eigen::AngleAxisd(0.5, Vec3(1.0, 2.0, 3.0).normalized()).toRotationMatrix();
    cfg.formation.omega_f_F = Vec3(0.2, -0.4, 0.9);
    const Controller c(cfg);
    const Mat3 S = skew(cfg.formation.omega_f_F);
    auto state = [](double t) {
      DroneState x = at(Vec3(0.3, -0.2, -1.0) + t * Vec3(0.4, 0.1, -0.2));
      x.v_W = Vec3(0.4, 0.1, -0.2);
      return x;
    };
    auto p_e = [&](double t) { return c.error_state(state(t), t).p_e_F; };
    auto v_e = [&](double t) { return c.error_state(state(t), t).v_e_F; };
    for (const double t : {0.0, 1.3, 4.0}) {
      THEN("p_e' = -S(w_f) p_e + v_e and v_e' = -S(w_f) v_e + R_f^T rho_r'' (a = 0), t = " << t) {
        const double h = 1e-3;  // five-point: h^4 |w_f|^5 |p|/30 + eps/h < 1e-12
        const Vec3 p_dot = (-p_e(t + 2 * h) + 8.0 * p_e(t + h) - 8.0 * p_e(t - h) + p_e(t - 2 * h)) / (12.0 * h);
        const Vec3 v_dot = (-v_e(t + 2 * h) + 8.0 * v_e(t + h) - 8.0 * v_e(t - h) + v_e(t - 2 * h)) / (12.0 * h);
        CHECK((p_dot - (-S * p_e(t) + v_e(t))).norm() < 1e-10);
        CHECK((v_dot - (-S * v_e(t) + S * S * cfg.p_r_F)).norm() < 1e-10);  // R_f^T rho_r'' = S^2 p_r
      }
    }
  }
}

SCENARIO("A drone started on its rotating reference stays on it", "[agent][controller]") {
  GIVEN("a formation turning at 0.6 rad/s about z, the drone at rho_r with R_r, rho_r', omega_r") {
    ControllerConfig cfg = hover_config();
    cfg.formation.omega_f_F = Vec3(0.0, 0.0, 0.6);
    cfg.tick_s = 1e-3;
    Controller c(cfg);
    const BodyParams body;
    const Reference r0 = reference_at(cfg.formation, cfg.p_r_F, body.mass_kg, 0.0);
    DroneState x;
    x.rho_W = r0.rho_r_W;
    x.v_W = r0.R_f * r0.v_r_F;
    x.q_WB = Quat(r0.R_r);
    x.w_B = r0.omega_r_B;
    WHEN("flown for 3 s, 1 ms ticks, 0.5 ms plant steps") {
      double worst_p = 0.0, worst_att = 0.0;
      Status worst_status = Status::ok;
      for (int k = 0; k < 3000; ++k) {
        const double t = k * 1e-3;
        const ControlOutput out = c.update(x, {}, t);
        worst_status = std::max(worst_status, out.status);
        for (int n = 0; n < 2; ++n) x = plant::rk4_step(x, out.command, 5e-4, body);
        const Reference r = reference_at(cfg.formation, cfg.p_r_F, body.mass_kg, t + 1e-3);
        worst_p = std::max(worst_p, (x.rho_W - r.rho_r_W).norm());
        worst_att = std::max(worst_att, Eigen::AngleAxisd(r.R_r.transpose() * x.q_WB.toRotationMatrix()).angle());
      }
      THEN("it tracks the circle: the only error is the 1 ms command hold") {
        // |w_r| = |w_f| * tilt = 0.6 * (0.6^2 * 0.5 / g) = 0.011 rad/s. A command held over h = 1 ms
        // misses the continuous one by h |w_f| |w_r| in rate, i.e. h^2 |w_f| |w_r|/2 = 3e-9 rad per tick,
        // which the loop (LES) keeps at that order; the position follows as g * that / kp = 1e-8 m.
        // Bounds: 30x those estimates (the loop's gain from a per-tick kick to the steady lag is O(10)).
        CHECK(worst_status == Status::ok);
        CHECK(worst_att < 1e-7);
        CHECK(worst_p < 3e-7);
      }
    }
  }
}

SCENARIO("The agent-mode omega_d' is a backward difference over the agent's own ticks", "[agent][controller]") {
  GIVEN("Feedforward::agent, a drone off its reference so that omega_d changes from tick to tick") {
    ControllerConfig cfg = hover_config();
    cfg.feedforward = Feedforward::agent;
    Controller c(cfg);
    DroneState x = at(Vec3(-0.3, 0.1, -1.4));
    x.v_W = Vec3(0.2, -0.3, 0.1);
    auto moved = [&](double t) {  // the drone drifts; only the sampled states matter here
      DroneState y = x;
      y.rho_W += t * x.v_W;
      return y;
    };
    const double T = cfg.tick_s;
    const ControlOutput o0 = c.update(moved(0.0), {}, 0.0);
    const ControlOutput o1 = c.update(moved(T), {}, T);
    DroneState bad = moved(2 * T);
    bad.rho_W.x() = kNaN;
    const ControlOutput o2 = c.update(bad, {}, 2 * T);
    const ControlOutput o3 = c.update(moved(3 * T), {}, 3 * T);
    const ControlOutput o4 = c.update(moved(4 * T), {}, 4 * T);
    THEN("0 at the first tick, (w_d(t_k) - w_d(t_k-1))/T after, 0 again after an invalid tick") {
      CHECK(o0.target.omega_d_dot == Vec3::Zero());
      CHECK(o0.target.omega_d.norm() > 0.0);
      CHECK((o1.target.omega_d_dot - (o1.target.omega_d - o0.target.omega_d) / T).norm() < 1e-15 / T);
      CHECK(o1.target.omega_d_dot.norm() > 0.0);
      CHECK(o2.status == Status::state_invalid);
      CHECK(o3.target.omega_d_dot == Vec3::Zero());
      CHECK((o4.target.omega_d_dot - (o4.target.omega_d - o3.target.omega_d) / T).norm() < 1e-15 / T);
    }
  }
}
