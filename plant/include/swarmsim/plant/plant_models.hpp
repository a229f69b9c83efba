#pragma once
// The plant's models beyond the rigid body (docs/MODELS.md), each off by default:
// - gusts: every axis of a force in W and a torque in B a stationary Ornstein-Uhlenbeck process
//   x' = -x / tau + sigma sqrt(2 / tau) xi (variance sigma^2, autocorrelation exp(-|lag| / tau)),
//   advanced once per control tick by its exact discretisation x_{k+1} = a x_k + sigma sqrt(1 - a^2) n_k,
//   a = exp(-dt / tau), started from the stationary law, seeded per drone;
// - motors: the applied thrust and torque follow the limited command through a first-order lag
//   y' = (u - y) / T, advanced exactly per RK4 substep (y_{n+1} = u + (y_n - u) e^{-h/T}); the
//   substep is integrated with the lag's mean over it, u + (y_n - u) (T/h)(1 - e^{-h/T}).
#include <array>
#include <cstdint>

#include "swarmsim/core/types.hpp"
#include "swarmsim/netem/rng.hpp"
#include "swarmsim/plant/dynamics.hpp"
#include "swarmsim/scenario/scenario.hpp"

namespace swarmsim::plant {

// One stationary OU variate per axis, six axes (force x, y, z in W, torque x, y, z in B).
class GustProcess {
 public:
  // dt: the step it is advanced by [s]; the first value is drawn from the stationary law.
  GustProcess(const Gusts& g, double dt_s, std::uint64_t seed);
  const Disturbance& value() const { return d_; }
  void advance();

 private:
  void draw(double scale_force, double scale_torque);
  netem::Rng rng_;
  double a_, force_sigma_, torque_sigma_;
  Disturbance d_;
};

// Seed of drone `id`'s gusts in a scenario (a sub-stream of the pair (id, id), which no link uses).
std::uint64_t gust_seed(std::uint64_t scenario_seed, DroneId id);

// The first-order lag of one step of length h with the command u held: the value after it (y_next)
// and its mean over the step (what the substep is integrated with).
struct LagStep {
  Command y_next;
  Command mean;
};
LagStep motor_lag_step(const Command& y, const Command& u, double h_s, double time_constant_s);

}  // namespace swarmsim::plant
