// Free flight of the rigid body (3.76): SO(3) invariants, agreement with an independent model
// written here from (3.76) in body velocity nu with a rotation matrix, and conservation laws.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <vector>

#include "swarmsim/core/so3.hpp"
#include "swarmsim/plant/dynamics.hpp"
#include "test_rng.hpp"

using namespace swarmsim;

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// Independent model: (3.76a-d) literally, state (rho, nu, R, w), classical RK4 on all 18 numbers,
// R projected back onto SO(3) (nearest rotation, R = U V^T) after every step.
struct BodyModel {
  Vec3 rho, nu;
  Mat3 R;
  Vec3 w;
};
struct BodyModelDot {
  Vec3 rho, nu;
  Mat3 R;
  Vec3 w;
};

BodyModelDot model_derivative(const BodyModel& x, double f, const Vec3& tau, const BodyParams& b) {
  const Vec3 Jd = b.inertia_diag_kgm2;
  const Vec3 Jw = Jd.cwiseProduct(x.w);
  BodyModelDot d;
  d.rho = x.R * x.nu;                                                             // (3.76a)
  d.nu = -x.w.cross(x.nu) + kGravity * x.R.transpose() * e3 - (f / b.mass_kg) * e3;  // (3.76b)
  d.R = x.R * skew(x.w);                                                          // (3.76c)
  d.w = (Jw.cross(x.w) + tau).cwiseQuotient(Jd);                                  // (3.76d)
  return d;
}

BodyModel model_add(const BodyModel& x, const BodyModelDot& d, double h) {
  return {x.rho + h * d.rho, x.nu + h * d.nu, x.R + h * d.R, x.w + h * d.w};
}

BodyModel model_rk4(const BodyModel& x, double f, const Vec3& tau, double h, const BodyParams& b) {
  const BodyModelDot k1 = model_derivative(x, f, tau, b);
  const BodyModelDot k2 = model_derivative(model_add(x, k1, 0.5 * h), f, tau, b);
  const BodyModelDot k3 = model_derivative(model_add(x, k2, 0.5 * h), f, tau, b);
  const BodyModelDot k4 = model_derivative(model_add(x, k3, h), f, tau, b);
  BodyModel y = x;
  y.rho += h / 6.0 * (k1.rho + 2.0 * k2.rho + 2.0 * k3.rho + k4.rho);
  y.nu += h / 6.0 * (k1.nu + 2.0 * k2.nu + 2.0 * k3.nu + k4.nu);
  y.R += h / 6.0 * (k1.R + 2.0 * k2.R + 2.0 * k3.R + k4.R);
  y.w += h / 6.0 * (k1.w + 2.0 * k2.w + 2.0 * k3.w + k4.w);
  Eigen::JacobiSVD<Mat3> svd(y.R, Eigen::ComputeFullU | Eigen::ComputeFullV);
  y.R = svd.matrixU() * svd.matrixV().transpose();
  return y;
}

double rotation_angle(const Mat3& A, const Mat3& B) {  // geodesic distance on SO(3) [rad]
  return 2.0 * std::asin(std::min(1.0, (A - B).norm() / (2.0 * std::sqrt(2.0))));
}

// Smooth inputs: thrust around hover, torques that spin the body up to a few rad/s.
double thrust_at(double t, const BodyParams& b) { return b.mass_kg * kGravity * (1.0 + 0.3 * std::sin(3.1 * t)); }
Vec3 torque_at(double t) { return 1e-4 * Vec3(std::sin(3.0 * t), std::cos(2.0 * t), 0.5 * std::sin(5.0 * t)); }

struct Gap {
  double position_m = 0.0, velocity_mps = 0.0, attitude_rad = 0.0, rate_radps = 0.0;
};

// Flies both models for T at step h and returns the largest gap along the way.
Gap fly_both(double T, double h) {
  const BodyParams body;
  DroneState x;
  x.rho_W = Vec3(0.3, -0.2, -50.0);
  x.v_W = Vec3(1.0, -0.5, 0.2);
  x.q_WB = Quat(Eigen::AngleAxisd(0.7, Vec3(1.0, 2.0, -0.5).normalized()));
  x.w_B = Vec3(0.5, -1.0, 2.0);
  BodyModel m{x.rho_W, x.q_WB.toRotationMatrix().transpose() * x.v_W, x.q_WB.toRotationMatrix(), x.w_B};
  Gap gap;
  const int n = static_cast<int>(std::lround(T / h));
  for (int k = 0; k < n; ++k) {
    const double t = k * h;
    const double f = thrust_at(t, body);
    const Vec3 tau = torque_at(t);
    x = plant::rk4_step(x, Command{f, tau}, h, body);
    m = model_rk4(m, f, tau, h, body);
    const Mat3 R = x.q_WB.toRotationMatrix();
    gap.position_m = std::max(gap.position_m, (x.rho_W - m.rho).norm());
    gap.velocity_mps = std::max(gap.velocity_mps, (x.v_W - m.R * m.nu).norm());
    gap.attitude_rad = std::max(gap.attitude_rad, rotation_angle(R, m.R));
    gap.rate_radps = std::max(gap.rate_radps, (x.w_B - m.w).norm());
  }
  return gap;
}

}  // namespace

SCENARIO("RK4 keeps the attitude on SO(3) under random inputs", "[plant]") {
  GIVEN("a drone high in the air and 10^4 random thrust/torque steps (seeded)") {
    test::Rng rng(0x5eed'0001);
    const BodyParams body;
    DroneState x;
    x.rho_W = Vec3(0.0, 0.0, -1e4);  // never reaches the ground in 10 s
    x.q_WB = rng.rotation();
    x.w_B = rng.vec(-2.0, 2.0);
    double worst_q = 0.0, worst_R = 0.0;
    for (int k = 0; k < 10000; ++k) {
      const Command u{rng.uniform(0.0, 2.0 * body.mass_kg * kGravity), rng.vec(-1e-3, 1e-3)};
      x = plant::rk4_step(x, u, 1e-3, body);
      worst_q = std::max(worst_q, std::abs(x.q_WB.norm() - 1.0));
      worst_R = std::max(worst_R, so3_defect(x.q_WB.toRotationMatrix()));
    }
    THEN("|q| = 1 and R is a rotation after every step") {
      // Renormalised every step: only a few ulps of roundoff remain.
      CHECK(worst_q < 1e-12);
      CHECK(worst_R < 1e-12);
      CHECK(x.w_B.allFinite());
    }
  }
}

SCENARIO("The plant agrees with an independent body-velocity model of (3.76)", "[plant]") {
  GIVEN("2 s of flight at 1 kHz with smooth thrust and torques, rates up to ~3 rad/s") {
    const Gap g = fly_both(2.0, 1e-3);
    THEN("positions and attitudes agree to the RK4 truncation error") {
      // Global RK4 error <= T h^4 |x^(5)|: rotation |w|^5 ~ 3^5 -> 2*1e-12*243 = 5e-10 rad;
      // translation (f/m)|w|^3 ~ 10*27 -> velocity 5e-10 m/s, position T*that = 1e-9 m.
      CHECK(g.position_m < 1e-9);
      CHECK(g.velocity_mps < 1e-9);
      CHECK(g.attitude_rad < 5e-10);
      // (3.76d) involves w and tau only: both integrate the same ODE, roundoff (~2000 steps * eps * 3).
      CHECK(g.rate_radps < 2e3 * kEps * 3.0);
    }
    THEN("the gap is truncation error: it shrinks like h^4 when h is halved") {
      const Gap coarse = fly_both(2.0, 4e-3);
      const Gap fine = fly_both(2.0, 2e-3);
      // Fourth order: ratio 16 expected; > 10 rejects a first- or second-order discrepancy.
      CHECK(coarse.position_m / fine.position_m > 10.0);
      CHECK(coarse.attitude_rad / fine.attitude_rad > 10.0);
    }
  }
}

namespace {
struct Invariants {
  double energy_rel = 0.0, momentum_rel = 0.0;
};
// Torque-free tumbling near the (unstable) intermediate axis for T seconds at step h.
Invariants tumble(double T, double h) {
  const BodyParams body;
  const Mat3 J = body.J();
  DroneState x;
  x.rho_W = Vec3(0.0, 0.0, -1e3);
  x.q_WB = Quat(Eigen::AngleAxisd(0.3, Vec3(0.2, 1.0, 0.4).normalized()));
  x.w_B = Vec3(0.3, 4.0, 0.2);
  const double E0 = 0.5 * x.w_B.dot(J * x.w_B);
  const Vec3 L0 = x.q_WB.toRotationMatrix() * J * x.w_B;
  Invariants inv;
  const int n = static_cast<int>(std::lround(T / h));
  for (int k = 0; k < n; ++k) {
    x = plant::rk4_step(x, Command{0.0, Vec3::Zero()}, h, body);  // f = 0: free fall, tau = 0
    const double E = 0.5 * x.w_B.dot(J * x.w_B);
    const Vec3 L = x.q_WB.toRotationMatrix() * J * x.w_B;
    inv.energy_rel = std::max(inv.energy_rel, std::abs(E - E0) / E0);
    inv.momentum_rel = std::max(inv.momentum_rel, (L - L0).norm() / L0.norm());
  }
  return inv;
}
}  // namespace

SCENARIO("Torque-free tumbling conserves angular momentum in W and rotational energy", "[plant]") {
  GIVEN("a body spun at 4 rad/s near its intermediate axis, tau = 0, for 10 s at 1 kHz") {
    const Invariants inv = tumble(10.0, 1e-3);
    THEN("R J w and w^T J w / 2 are conserved to RK4 accuracy") {
      // RK4 global relative error <= T |w| (|w| h)^4 = 10*4*(4e-3)^4 = 1e-8.
      CHECK(inv.energy_rel < 1e-8);
      CHECK(inv.momentum_rel < 1e-8);
    }
    THEN("the drift is truncation error of order 4 (halving h divides it by ~16)") {
      const Invariants coarse = tumble(10.0, 4e-3), fine = tumble(10.0, 2e-3);
      CHECK(coarse.momentum_rel / fine.momentum_rel > 10.0);
      CHECK(coarse.energy_rel / fine.energy_rel > 10.0);
    }
  }
}

SCENARIO("Hover is an equilibrium of free flight", "[plant]") {
  const BodyParams body;
  for (const double yaw : {0.0, 0.8, -2.5}) {
    GIVEN("a level drone (yaw " << yaw << " rad) at 1.5 m altitude, f = m g, tau = 0") {
      DroneState x;
      x.rho_W = Vec3(0.4, -0.3, -1.5);
      x.q_WB = Quat(Eigen::AngleAxisd(yaw, e3));
      const Command u{body.mass_kg * kGravity, Vec3::Zero()};
      THEN("the derivative is zero except for roundoff") {
        const plant::StateDot d = plant::derivative(x, u, body);
        // g - (m g)/m and R e3 of a yaw quaternion: a few ulps of g.
        CHECK(d.rho_dot.norm() == 0.0);
        CHECK(d.v_dot.norm() <= 8.0 * kEps * kGravity);
        CHECK(d.q_dot.norm() == 0.0);
        CHECK(d.w_dot.norm() == 0.0);
      }
      THEN("1000 RK4 steps leave it where it was (to accumulated roundoff)") {
        DroneState y = x;
        for (int k = 0; k < 1000; ++k) y = plant::rk4_step(y, u, 1e-3, body);
        // Velocity roundoff 1000 * 8 eps g accumulates into position at most T times that.
        CHECK((y.rho_W - x.rho_W).norm() <= 1e3 * 8.0 * kEps * kGravity);
        CHECK(y.v_W.norm() <= 1e3 * 8.0 * kEps * kGravity);
        // Only renormalisation touches q (q' = 0): at most an ulp or two per step.
        CHECK(y.q_WB.angularDistance(x.q_WB) <= 1e3 * 4.0 * kEps);
      }
    }
  }
}
