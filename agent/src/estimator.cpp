#include "swarmsim/agent/estimator.hpp"

#include <cmath>

namespace swarmsim::agent {

StateEstimator::StateEstimator(const EstimateModel& m, std::uint64_t seed, double tick_s)
    : m_(m), rng_(seed), tick_s_(tick_s) {
  for (int a = 0; a < 3; ++a) alpha_[a] = m.lag_s[a] > 0.0 ? -std::expm1(-tick_s / m.lag_s[a]) : 1.0;
}

std::uint64_t estimator_seed(std::uint64_t scenario_seed, DroneId id) {
  return netem::stream_seed(netem::derive_seed(scenario_seed, id, id), 0x657374);  // "est"
}

DroneState StateEstimator::update(const DroneState& x) {
  if (!started_) {  // the estimator starts where the drone is (its known start)
    started_ = true;
    p_lag_ = x.rho_W;
    v_lag_ = x.v_W;
  } else {  // exact discretisation of tau y' = x - y with x held over the tick; no lag: y = x
    for (int a = 0; a < 3; ++a) {
      p_lag_[a] = alpha_[a] == 1.0 ? x.rho_W[a] : p_lag_[a] + alpha_[a] * (x.rho_W[a] - p_lag_[a]);
      v_lag_[a] = alpha_[a] == 1.0 ? x.v_W[a] : v_lag_[a] + alpha_[a] * (x.v_W[a] - v_lag_[a]);
    }
  }
  DroneState out = x;
  out.rho_W = p_lag_ + m_.bias_p_m;
  out.v_W = v_lag_ + m_.bias_v_mps;
  if (m_.flow_coupling) {
    // Flow gives horizontal velocity as (angular flow) x height: with the estimated height h_hat it
    // reads v_xy h_hat / h; the position integrates that error. Altitude h = -z (NED).
    const double h = -x.rho_W.z();
    const double h_hat = -out.rho_W.z();
    Vec3 dv = Vec3::Zero();
    if (h >= m_.min_height_m && h_hat >= m_.min_height_m) {
      const double scale = h_hat / h - 1.0;
      dv.x() = x.v_W.x() * scale;
      dv.y() = x.v_W.y() * scale;
    }
    dp_flow_ += dv * tick_s_;
    out.v_W += dv;
    out.rho_W += dp_flow_;
  }
  // Noise: one N(0,1) draw per axis for p, then per axis for v, every tick (fixed stream use).
  for (int a = 0; a < 3; ++a) out.rho_W[a] += m_.noise_p_m[a] * rng_.normal();
  for (int a = 0; a < 3; ++a) out.v_W[a] += m_.noise_v_mps[a] * rng_.normal();
  return out;
}

}  // namespace swarmsim::agent
