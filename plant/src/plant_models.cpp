#include "swarmsim/plant/plant_models.hpp"

#include <cmath>

namespace swarmsim::plant {

GustProcess::GustProcess(const Gusts& g, double dt_s, std::uint64_t seed)
    : rng_(seed), a_(std::exp(-dt_s / g.correlation_time_s)), force_sigma_(g.force_sigma_N),
      torque_sigma_(g.torque_sigma_Nm) {
  draw(force_sigma_, torque_sigma_);  // x_0 ~ N(0, sigma^2): stationary from t = 0
}

void GustProcess::draw(double scale_force, double scale_torque) {
  for (int k = 0; k < 3; ++k) d_.force_W[k] = a_ * d_.force_W[k] + scale_force * rng_.normal();
  for (int k = 0; k < 3; ++k) d_.torque_B[k] = a_ * d_.torque_B[k] + scale_torque * rng_.normal();
}

void GustProcess::advance() {
  const double q = std::sqrt(1.0 - a_ * a_);  // exact OU step: the variance stays sigma^2
  draw(force_sigma_ * q, torque_sigma_ * q);
}

std::uint64_t gust_seed(std::uint64_t scenario_seed, DroneId id) {
  return netem::stream_seed(netem::derive_seed(scenario_seed, id, id), 0x6775737473ULL);  // "gusts"
}

LagStep motor_lag_step(const Command& y, const Command& u, double h, double T) {
  const double e = std::exp(-h / T);
  const double m = -std::expm1(-h / T) * (T / h);  // mean of e^{-s/T} over [0, h]; expm1: 1 - e cancels for h << T
  LagStep r;
  r.y_next.f_N = u.f_N + (y.f_N - u.f_N) * e;
  r.y_next.tau_B = u.tau_B + (y.tau_B - u.tau_B) * e;
  r.mean.f_N = u.f_N + (y.f_N - u.f_N) * m;
  r.mean.tau_B = u.tau_B + (y.tau_B - u.tau_B) * m;
  return r;
}

}  // namespace swarmsim::plant
