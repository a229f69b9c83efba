// The plant's models beyond (3.76) (docs/MODELS.md): the motors' first-order lag against its closed
// form, the gusts' Ornstein-Uhlenbeck process against its variance and correlation time, and the
// plant step with both off equal to the rigid body alone.
#include <catch2/catch.hpp>
#include <cmath>
#include <optional>
#include <vector>

#include "swarmsim/plant/dynamics.hpp"
#include "swarmsim/plant/plant_models.hpp"
#include "swarmsim/plant/plant_step.hpp"

using namespace swarmsim;

namespace {
Scenario one_drone(double altitude) {
  Scenario s;
  s.name = "t";
  s.duration_s = 10.0;
  DroneSpec d;
  d.id = 1;
  d.p_r_F = Vec3(0, 0, -1);
  d.initial.rho_W = Vec3(0, 0, -altitude);
  s.drones.push_back(d);
  return s;
}
}  // namespace

TEST_CASE("motor lag: the step response is u (1 - exp(-t/T)) at every substep, and its mean integrates it", "[plant][models]") {
  const double T = 0.04, h = 1e-3, u = 0.9;
  Command y;
  double integral = 0.0;  // of y over time, by the steps' means
  for (int n = 1; n <= 400; ++n) {
    const plant::LagStep s = plant::motor_lag_step(y, Command{u, Vec3(2e-3, -1e-3, 5e-4)}, h, T);
    integral += s.mean.f_N * h;
    y = s.y_next;
    const double t = n * h;
    const double exact = u * (1.0 - std::exp(-t / T));
    CHECK(std::abs(y.f_N - exact) <= 1e-14);
    CHECK(std::abs(y.tau_B.x() - 2e-3 * (1.0 - std::exp(-t / T))) <= 1e-16);
    // closed form of the integral: u (t - T (1 - e^{-t/T}))
    CHECK(std::abs(integral - u * (t - T * (1.0 - std::exp(-t / T)))) <= 1e-14);
  }
  // 63.2 % after one time constant (the definition of T)
  Command z;
  for (int n = 0; n < 40; ++n) z = plant::motor_lag_step(z, Command{1.0, Vec3::Zero()}, h, T).y_next;
  CHECK(z.f_N == Approx(1.0 - std::exp(-1.0)).epsilon(1e-12));
}

TEST_CASE("motor lag: a time constant far beyond the step keeps the motors where they were (the mean is not u)", "[plant][models]") {
  // The mean of e^{-s/T} over [0, h] is (T/h)(1 - e^{-h/T}) = 1 - x/2 + x^2/6 - ... with x = h/T: from its
  // series, not from 1 - e^{-x}, which rounds to 0 for x below 1.1e-16 (the motors then vanish).
  const double h = 1e-3, y = 0.2, u = 0.9;
  for (const double T : {1e9, 1e11, 1e13, 3e13, 1e14, 1e18}) {
    const double x = h / T;
    const double m = 1.0 - x / 2.0 + x * x / 6.0;
    const plant::LagStep s = plant::motor_lag_step(Command{y, Vec3::Zero()}, Command{u, Vec3::Zero()}, h, T);
    CHECK(std::abs(s.mean.f_N - (u + (y - u) * m)) <= 1e-15);
    CHECK(std::abs(s.y_next.f_N - (y + (u - y) * x)) <= 1e-15);  // y + (u - y)(1 - e^{-x}), to first order in x
  }
}

TEST_CASE("motor lag in the plant step: a level drone's vertical velocity is the closed form of the lagged thrust", "[plant][models]") {
  Scenario s = one_drone(1.0);
  s.motors = MotorLag{true, 0.05};
  plant::PlantStep p(s);
  const double m = s.drones[0].body.mass_kg, f = 0.9, T = 0.05;
  std::vector<std::optional<Command>> answers{Command{f, Vec3::Zero()}};
  for (int k = 0; k < 60; ++k) {
    p.step(k * 0.005, answers);
    const double t = (k + 1) * 0.005;
    // v_z(t) = g t - (f/m) (t - T (1 - e^{-t/T})), NED (down positive), from v_z(0) = 0, thrust from 0
    const double v_exact = kGravity * t - f / m * (t - T * (1.0 - std::exp(-t / T)));
    CHECK(std::abs(p.state(0).v_W.z() - v_exact) <= 1e-12);
    CHECK(p.actuator(0).f_N == Approx(f * (1.0 - std::exp(-t / T))).epsilon(1e-12));
    CHECK(p.applied(0).f_N == f);
  }
}

TEST_CASE("gusts: each axis is stationary with variance sigma^2 and correlation time tau", "[plant][models]") {
  const Gusts g{true, 0.02, 3e-4, 0.05};
  const double dt = 0.005;
  const double a = std::exp(-dt / g.correlation_time_s);
  plant::GustProcess p(g, dt, plant::gust_seed(7, 1));
  const int N = 400000;
  const int lag_tau = static_cast<int>(std::lround(g.correlation_time_s / dt));  // 10 steps = tau
  std::vector<double> fx(N), tz(N);
  for (int k = 0; k < N; ++k) {
    fx[k] = p.value().force_W.x();
    tz[k] = p.value().torque_B.z();
    p.advance();
  }
  auto moments = [&](const std::vector<double>& x, double sigma) {
    double mean = 0, var = 0, c1 = 0, ctau = 0;
    for (double v : x) mean += v;
    mean /= N;
    for (int k = 0; k < N; ++k) var += (x[k] - mean) * (x[k] - mean);
    var /= N;
    for (int k = 0; k + 1 < N; ++k) c1 += (x[k] - mean) * (x[k + 1] - mean);
    for (int k = 0; k + lag_tau < N; ++k) ctau += (x[k] - mean) * (x[k + lag_tau] - mean);
    c1 /= (N - 1) * var;
    ctau /= (N - lag_tau) * var;
    // AR(1) with coefficient a: sd(var^)/sigma^2 ~ sqrt(2 (1 + a^2) / (N (1 - a^2))); sd(r1) ~ sqrt((1 - a^2) / N)
    const double sd_var = std::sqrt(2.0 * (1 + a * a) / (N * (1 - a * a)));
    const double sd_r1 = std::sqrt((1 - a * a) / N);
    INFO("sigma " << sigma << ": var/sigma^2 = " << var / (sigma * sigma) << ", r1 = " << c1 << " (a = " << a
                  << "), r(tau) = " << ctau);
    CHECK(std::abs(var / (sigma * sigma) - 1.0) < 5 * sd_var);
    CHECK(std::abs(c1 - a) < 5 * sd_r1);
    CHECK(std::abs(-dt / std::log(c1) / g.correlation_time_s - 1.0) < 0.02);  // tau from the lag-1 correlation
    CHECK(std::abs(ctau - std::exp(-1.0)) < 0.02);                            // e^{-1} one tau apart
    CHECK(std::abs(mean) < 5 * sigma * std::sqrt((1 + a) / ((1 - a) * N)));
  };
  moments(fx, g.force_sigma_N);
  moments(tz, g.torque_sigma_Nm);
}

TEST_CASE("gusts: seeded per drone; a seed gives the same draws, another seed or drone others", "[plant][models]") {
  const Gusts g{true, 0.02, 0.0, 1.0};
  plant::GustProcess a(g, 0.005, plant::gust_seed(1, 1)), b(g, 0.005, plant::gust_seed(1, 1)),
      c(g, 0.005, plant::gust_seed(1, 2)), d(g, 0.005, plant::gust_seed(2, 1));
  for (int k = 0; k < 10; ++k) {
    CHECK(a.value().force_W == b.value().force_W);
    CHECK(a.value().force_W != c.value().force_W);
    CHECK(a.value().force_W != d.value().force_W);
    CHECK(a.value().torque_B == Vec3::Zero());  // torque_sigma 0
    a.advance();
    b.advance();
    c.advance();
    d.advance();
  }
}

TEST_CASE("gusts in the plant step: the force held over each tick moves a hovering drone as integrated by hand; nothing on the ground", "[plant][models]") {
  Scenario s = one_drone(1.0);
  s.gusts = Gusts{true, 0.01, 0.0, 0.1};
  plant::PlantStep p(s);
  plant::GustProcess twin(s.gusts, 0.005, plant::gust_seed(s.seed, 1));  // the same draws
  const double m = s.drones[0].body.mass_kg, dt = 0.005;
  std::vector<std::optional<Command>> hover{Command{m * kGravity, Vec3::Zero()}};
  Vec3 x = Vec3::Zero(), v = Vec3::Zero();
  for (int k = 0; k < 100; ++k) {
    const Vec3 F = twin.value().force_W;
    CHECK(p.gust(0).force_W == F);
    p.step(k * dt, hover);
    x += v * dt + F / (2 * m) * dt * dt;  // the hover thrust cancels g; F constant over the tick
    v += F / m * dt;
    twin.advance();
    for (int i = 0; i < 2; ++i) CHECK(std::abs(p.state(0).rho_W[i] - x[i]) <= 1e-12 + 1e-9 * std::abs(x[i]));
  }
  CHECK(std::abs(x.x()) > 1e-4);  // it did move
  Scenario g0 = one_drone(0.0);  // on the ground, motors off: the ground holds it
  g0.gusts = s.gusts;
  plant::PlantStep q(g0);
  std::vector<std::optional<Command>> off{Command{}};
  for (int k = 0; k < 100; ++k) q.step(k * 0.005, off);
  CHECK(q.state(0).rho_W == Vec3::Zero());
}

TEST_CASE("plant models off: the plant step is the rigid body alone, bit for bit", "[plant][models]") {
  const Scenario s = one_drone(1.0);
  plant::PlantStep p(s);
  DroneState x = s.drones[0].initial;
  const Command u{0.7, Vec3(1e-4, -2e-4, 3e-5)};
  std::vector<std::optional<Command>> answers{u};
  for (int k = 0; k < 50; ++k) {
    p.step(k * 0.005, answers);
    for (int m = 0; m < 5; ++m) x = plant::rk4_step(x, u, 1e-3, s.drones[0].body);
    REQUIRE(p.state(0).rho_W == x.rho_W);
    REQUIRE(p.state(0).q_WB.coeffs() == x.q_WB.coeffs());
    REQUIRE(p.state(0).w_B == x.w_B);
  }
}
