// The attitude loop: the plant's rotational dynamics (3.76c-d) under the torque (3.125) must be the
// error dynamics (3.126), and they must converge almost globally at the rate of their linearisation.
#include <catch2/catch.hpp>
#include <cmath>
#include <algorithm>
#include <limits>
#include <numbers>
#include <vector>

#include "sphere_path.hpp"
#include "swarmsim/agent/attitude_law.hpp"
#include "swarmsim/agent/reference.hpp"
#include "swarmsim/agent/thrust_direction.hpp"
#include "swarmsim/core/so3.hpp"
#include "swarmsim/plant/dynamics.hpp"
#include "test_rng.hpp"

using namespace swarmsim;
using namespace swarmsim::agent;

namespace {

double angle_of(const Mat3& R) { return Eigen::AngleAxisd(R).angle(); }

// (3.126b) right-hand side divided by J (K_w = k_w J, K_R = k_R J): -k_w w~ + k_R sum_j k_j e_j x R~^T e_j.
Vec3 error_dynamics_rhs(const Mat3& R_tilde, const Vec3& w_tilde, const AttitudeGains& g) {
  Vec3 s = Vec3::Zero();
  for (int j = 0; j < 3; ++j) s += g.k_att[j] * Vec3::Unit(j).cross(R_tilde.transpose() * Vec3::Unit(j));
  return -g.k_w * w_tilde + g.k_R * s;
}

// Linearisation of (3.126) at (I, 0): R~ = exp(S(phi)), e_j x R~^T e_j = -(phi - phi_j e_j) + O(phi^2), so
// phi_j'' + k_w phi_j' + k_R kappa_j phi_j = 0 with kappa = (k2 + k3, k1 + k3, k1 + k2): J drops out.
// Slowest and fastest slow-mode rates [1/s].
struct LinearRates {
  double slowest, fastest_slow;
};
LinearRates linear_rates(const AttitudeGains& g) {
  const Vec3 kappa(g.k_att[1] + g.k_att[2], g.k_att[0] + g.k_att[2], g.k_att[0] + g.k_att[1]);
  auto slow = [&](double k) { return g.k_w / 2.0 - std::sqrt(g.k_w * g.k_w / 4.0 - g.k_R * k); };
  return {slow(kappa.minCoeff()), slow(kappa.maxCoeff())};
}

}  // namespace

SCENARIO("The attitude loop (3.126) converges from 100 random attitudes, near-180 degree ones included",
         "[agent][attitude]") {
  GIVEN("thesis gains (4.14): K_w = 30 J, K_R = 70 J, k = 0.9/1.0/1.1, a constant target R_r R_d") {
    const BodyParams body;
    const AttitudeGains g;
    const LinearRates lin = linear_rates(g);
    // kappa = (2.1, 2.0, 1.9): rates 15 - sqrt(225 - 70 kappa) = 6.17, 5.78, 5.41 per second.
    REQUIRE(lin.slowest == Approx(15.0 - std::sqrt(225.0 - 133.0)).epsilon(1e-12));
    test::Rng rng(0xa771'0001);
    AttitudeTarget target;
    target.R_r = rng.rotation().toRotationMatrix();
    target.R_d = tilt_rotation(Vec3(0.2, -0.1, 1.0).normalized());
    const Mat3 R_target = target.R_r * target.R_d;
    // Starts: 100 uniform on SO(3) plus 10 at 179.9 degrees from the target about random axes.
    std::vector<Quat> starts;
    for (int s = 0; s < 100; ++s) starts.push_back(rng.rotation());
    for (int s = 0; s < 10; ++s)
      starts.push_back(Quat(R_target * Eigen::AngleAxisd(std::numbers::pi - 1.7e-3, rng.unit()).toRotationMatrix()));

    WHEN("each is flown for 8 s at 1 kHz from a random rate |w_i| <= 1 rad/s") {
      // Time budget: from 0.05 rad (linear regime) to 1e-6 rad at the slowest linear rate 5.41/s takes
      // ln(5e4)/5.41 = 2.0 s. The rest (6 s) is for the large-angle phase, which is slow only near the
      // three unstable equilibria R~ = rotation by pi about e_j; the slowest escape from them is along
      // the direction with stiffness k_R (k2 - k3) = -7: rate -15 + sqrt(225 + 7) = 0.23/s, so 6 s
      // suffice unless a start lies within ~e^-1.4 * 0.05 rad of their stable manifolds (codimension >= 1;
      // with this seed none does: every start must pass).
      double worst_final = 0.0, worst_time = 0.0, min_rate = 1e9, max_rate = 0.0;
      for (const Quat& q0 : starts) {
        DroneState x;
        x.rho_W = Vec3(0.0, 0.0, -1e3);  // f = 0 does not enter (3.76c-d); the ground is far
        x.q_WB = q0;
        x.w_B = rng.vec(-1.0, 1.0) / std::sqrt(3.0);
        double t_lin = -1.0, t_a = -1.0, t_b = -1.0;
        for (int k = 0; k < 8000; ++k) {
          const Mat3 R = x.q_WB.toRotationMatrix();
          const double th = angle_of(R_target.transpose() * R);
          if (t_lin < 0.0 && th < 0.05) t_lin = k * 1e-3;
          if (t_a < 0.0 && th < 1e-3) t_a = k * 1e-3;
          if (t_b < 0.0 && th < 1e-7) t_b = k * 1e-3;
          x = plant::rk4_step(x, Command{0.0, attitude_torque(R, x.w_B, target, g, body.J())}, 1e-3, body);
        }
        worst_final = std::max(worst_final, angle_of(R_target.transpose() * x.q_WB.toRotationMatrix()));
        REQUIRE(t_b > 0.0);
        worst_time = std::max(worst_time, t_lin);
        const double rate = std::log(1e-3 / 1e-7) / (t_b - t_a);
        min_rate = std::min(min_rate, rate);
        max_rate = std::max(max_rate, rate);
      }
      THEN("all reach the target, and the tail decays at the linearisation's rates") {
        CHECK(worst_final < 1e-6);
        CHECK(worst_time < 6.0);
        // Between 1e-3 and 1e-7 rad the slow modes dominate: rate in [5.41, 6.17]/s, up to the 1 ms
        // sampling of the crossing times (1 ms in ~1.6 s: < 1%) and the 1 kHz hold (~h lambda^2: < 1%).
        CHECK(min_rate > 0.97 * lin.slowest);
        CHECK(max_rate < 1.03 * lin.fastest_slow);
      }
    }
  }
}

SCENARIO("Under attitude_torque the plant's attitude errors obey (3.126b) along a tracking trajectory",
         "[agent][attitude]") {
  GIVEN("a rotating formation (w_r != 0) and a smooth tilt R_d(t) from n(t), thesis gains") {
    const BodyParams body;
    const Mat3 J = body.J();
    const AttitudeGains g;
    Formation F;
    F.R_f0 = Eigen::AngleAxisd(0.4, Vec3(1.0, -1.0, 2.0).normalized()).toRotationMatrix();
    F.omega_f_F = Vec3(0.3, -0.5, 1.1);
    const Vec3 p_r(0.8, -0.4, 0.3);
    test::SpherePath path;  // polar angle 0.4 .. 0.55 rad on [0, 3] s, azimuth rate ~0.7-1.0 rad/s
    const double a[4] = {0.4, 0.1, -0.02, 0.0}, b[4] = {0.0, 0.7, 0.05, 0.0};
    std::copy(a, a + 4, path.a);
    std::copy(b, b + 4, path.b);
    auto target_at = [&](double t) {
      const Reference r = reference_at(F, p_r, body.mass_kg, t);
      AttitudeTarget tg;
      tg.R_r = r.R_r;
      tg.omega_r = r.omega_r_B;
      tg.omega_r_dot = r.omega_r_dot_B;
      tg.R_d = tilt_rotation(path.n(t));                                       // (3.118)
      tg.omega_d = tilt_rate(path.n(t), path.n_dot(t));                        // (3.119)
      tg.omega_d_dot = tilt_rate_dot(path.n(t), path.n_dot(t), path.n_ddot(t));
      return tg;
    };
    REQUIRE(target_at(0.5).omega_r.norm() > 0.05);
    DroneState x;
    x.rho_W = Vec3(0.0, 0.0, -1e3);
    x.q_WB = Quat(Eigen::AngleAxisd(1.0, Vec3(0.3, 1.0, -0.2).normalized()));
    x.w_B = Vec3(0.5, -0.8, 0.3);
    WHEN("flown for 3 s at 1 kHz, the torque held over each step") {
      const double h = 1e-3, delta = 1e-4;
      double worst = 0.0, scale = 0.0;
      for (int k = 0; k < 3000; ++k) {
        const double t = k * h;
        const Mat3 R = x.q_WB.toRotationMatrix();
        const Vec3 tau = attitude_torque(R, x.w_B, target_at(t), g, J);
        if (k % 25 == 0) {
          // d/dt w~ at t with this torque: five-point difference over +-delta, +-2 delta of the plant
          // flown from x (RK4 over 2e-4 s: error ~(|w| 2e-4)^5, nil), error delta^4 |w~^(5)|/30 with
          // |w~^(5)| <~ 25^5 |w~| (fastest mode 25/s): < 4e-11 |w~|; roundoff eps |w~|/delta.
          auto w_tilde_at = [&](double s) {
            const DroneState y = plant::rk4_step(x, Command{0.0, tau}, s, body);
            return attitude_errors(y.q_WB.toRotationMatrix(), y.w_B, target_at(t + s)).omega_tilde;
          };
          const Vec3 num = (-w_tilde_at(2 * delta) + 8.0 * w_tilde_at(delta) - 8.0 * w_tilde_at(-delta) +
                            w_tilde_at(-2 * delta)) / (12.0 * delta);
          const AttitudeErrors e = attitude_errors(R, x.w_B, target_at(t));
          const Vec3 rhs = error_dynamics_rhs(e.R_tilde, e.omega_tilde, g);
          worst = std::max(worst, (J * num - J * rhs).norm());
          scale = std::max(scale, (J * rhs).norm());
        }
        x = plant::rk4_step(x, Command{0.0, tau}, h, body);
      }
      THEN("J w~' = -K_w w~ + K_R sum k_j (e_j x R~^T e_j) everywhere along it") {
        // Relative to the largest |J w~'| seen: the difference errs < 4e-11 relative (above); the
        // target's own rates (tilt_rate_dot, omega_r_dot) are exact (checked in their own tests).
        CHECK(scale > 1e-6);  // the loop is working hard, not sitting at the target
        CHECK(worst < 1e-10 * scale);
      }
      THEN("it tracks the moving target") {
        const AttitudeErrors e = attitude_errors(x.q_WB.toRotationMatrix(), x.w_B, target_at(3.0));
        // 1 rad decays at >= 5.41/s over 3 s to ~1e-7; the 1 ms hold adds O(h |w_d'|) ~ 1e-4 rad/s lag.
        CHECK(angle_of(e.R_tilde) < 1e-4);
        CHECK(e.omega_tilde.norm() < 1e-3);
      }
    }
  }
}
