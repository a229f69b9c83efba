// The state estimate (agent/estimator.hpp): its statistics for a seed (mean = bias, variance = noise^2,
// axes independent), the lag's step and ramp responses in closed form, the flow coupling's
// horizontal velocity error, and its seeding.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "swarmsim/agent/estimator.hpp"

using namespace swarmsim;
using agent::StateEstimator;

namespace {
constexpr double kTick = 0.005;

DroneState hovering(const Vec3& rho, const Vec3& v = Vec3::Zero()) {
  DroneState x;
  x.rho_W = rho;
  x.v_W = v;
  return x;
}
}  // namespace

TEST_CASE("estimate: noise and bias statistics for a seed (a drone at rest)") {
  EstimateModel m;
  m.enabled = true;
  m.bias_p_m = Vec3(0.02, -0.03, 0.01);
  m.bias_v_mps = Vec3(-0.01, 0.0, 0.005);
  m.noise_p_m = Vec3(0.01, 0.02, 0.005);
  m.noise_v_mps = Vec3(0.05, 0.03, 0.02);
  StateEstimator est(m, agent::estimator_seed(42, 1), kTick);
  const DroneState x = hovering(Vec3(0.3, -0.2, -1.5));
  const int N = 40000;
  Eigen::Matrix<double, 6, 1> sum = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 6> sq = Eigen::Matrix<double, 6, 6>::Zero();
  for (int k = 0; k < N; ++k) {
    const DroneState e = est.update(x);
    Eigen::Matrix<double, 6, 1> d;
    d << e.rho_W - x.rho_W - m.bias_p_m, e.v_W - x.v_W - m.bias_v_mps;
    sum += d;
    sq += d * d.transpose();
    CHECK(e.q_WB.coeffs() == x.q_WB.coeffs());  // attitude and rates pass through
  }
  Eigen::Matrix<double, 6, 1> sigma;
  sigma << m.noise_p_m, m.noise_v_mps;
  const Eigen::Matrix<double, 6, 1> mean = sum / N;
  const Eigen::Matrix<double, 6, 6> cov = sq / N - mean * mean.transpose();
  for (int a = 0; a < 6; ++a) {
    INFO("component " << a);
    CHECK(std::abs(mean[a]) < 4.0 * sigma[a] / std::sqrt(double(N)));       // mean = bias
    CHECK(std::abs(cov(a, a) / (sigma[a] * sigma[a]) - 1.0) < 4.0 * std::sqrt(2.0 / N));  // variance = sigma^2
    for (int b = 0; b < a; ++b)  // independent axes: |correlation| < 4 / sqrt(N)
      CHECK(std::abs(cov(a, b) / (sigma[a] * sigma[b])) < 4.0 / std::sqrt(double(N)));
  }
}

TEST_CASE("estimate: seeded (same seed, same draws; another drone, others)") {
  EstimateModel m;
  m.enabled = true;
  m.noise_p_m = Vec3::Constant(0.01);
  StateEstimator a(m, agent::estimator_seed(7, 1), kTick), b(m, agent::estimator_seed(7, 1), kTick),
      c(m, agent::estimator_seed(7, 2), kTick);
  const DroneState x = hovering(Vec3(0, 0, -1));
  bool differ = false;
  for (int k = 0; k < 100; ++k) {
    const DroneState ea = a.update(x), eb = b.update(x), ec = c.update(x);
    CHECK(ea.rho_W == eb.rho_W);
    differ = differ || ea.rho_W != ec.rho_W;
  }
  CHECK(differ);
}

TEST_CASE("estimate: the lag's step response is 1 - exp(-t / tau) per axis") {
  EstimateModel m;
  m.enabled = true;
  m.lag_s = Vec3(0.1, 0.2, 0.0);  // z: no lag
  StateEstimator est(m, 1, kTick);
  est.update(hovering(Vec3::Zero()));  // starts at rest at the origin
  const Vec3 step(1.0, -2.0, 3.0);
  for (int k = 1; k <= 200; ++k) {
    const DroneState e = est.update(hovering(step, step));
    const double t = k * kTick;
    INFO("tick " << k);
    CHECK(e.rho_W.x() == Approx(1.0 - std::exp(-t / 0.1)).margin(1e-12));
    CHECK(e.rho_W.y() == Approx(-2.0 * (1.0 - std::exp(-t / 0.2))).margin(1e-12));
    CHECK(e.rho_W.z() == 3.0);
    CHECK(e.v_W.x() == Approx(1.0 - std::exp(-t / 0.1)).margin(1e-12));
  }
}

TEST_CASE("estimate: flow coupling, climbing while moving sideways, reads v_xy h_hat / h") {
  // Climb at r m/s with a lag tau on z: the altitude estimate trails by the discrete ramp lag
  // (1 - a) r dt / a, a = 1 - exp(-dt / tau); the flow then reads v_x h_hat / h. Level flight or a
  // pure climb: no coupling error.
  EstimateModel m;
  m.enabled = true;
  m.lag_s = Vec3(0.0, 0.0, 0.3);
  m.flow_coupling = true;
  const double r = 0.5, vx = 0.8, vy = -0.3;
  const double a = 1.0 - std::exp(-kTick / 0.3);
  const double lag = (1.0 - a) * r * kTick / a;
  for (const Vec3& v_xy : {Vec3(vx, vy, 0), Vec3(0, 0, 0)}) {
    StateEstimator est(m, 3, kTick);
    DroneState e;
    double h = 0.5;
    for (int k = 0; k < 3000; ++k, h += r * kTick)  // 15 s, 50 time constants: the transient (1 - a)^k is < 1e-21
      e = est.update(hovering(Vec3(0, 0, -h), Vec3(v_xy.x(), v_xy.y(), -r)));
    h -= r * kTick;  // the altitude of the last update
    const double h_hat = -e.rho_W.z();
    CHECK(h - h_hat == Approx(lag).epsilon(1e-9));
    CHECK(e.v_W.x() == Approx(v_xy.x() * h_hat / h).margin(1e-14));
    CHECK(e.v_W.y() == Approx(v_xy.y() * h_hat / h).margin(1e-14));
  }
  // Level flight: h_hat = h, no error at all.
  StateEstimator level(m, 3, kTick);
  DroneState e;
  for (int k = 0; k < 100; ++k) e = level.update(hovering(Vec3(k * vx * kTick, 0, -1.5), Vec3(vx, 0, 0)));
  CHECK(e.v_W.x() == vx);
  CHECK(e.rho_W.x() == 99 * vx * kTick);
}
