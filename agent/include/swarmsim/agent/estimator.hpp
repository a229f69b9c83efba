#pragma once
// The state an agent believes (docs/AGENT_MODEL.md, part "estimate"): its drone's true position
// and velocity through a first-order lag, a constant bias and seeded white noise per W axis, and
// optionally the optical-flow height coupling. Attitude and body rates pass through. Pure: the
// harness passes the true state once per control tick.
#include <cstdint>

#include "swarmsim/core/agent_model.hpp"
#include "swarmsim/core/types.hpp"
#include "swarmsim/netem/rng.hpp"

namespace swarmsim::agent {

class StateEstimator {
 public:
  // seed: estimator_seed(scenario seed, drone id). tick_s: the control period.
  StateEstimator(const EstimateModel& m, std::uint64_t seed, double tick_s);

  // The estimate at this tick from the true state x (the first call initialises the lag at x).
  DroneState update(const DroneState& x);

 private:
  EstimateModel m_;
  netem::Rng rng_;
  double tick_s_;
  Vec3 alpha_;  // 1 - exp(-tick / lag) per axis (1: no lag)
  bool started_ = false;
  Vec3 p_lag_ = Vec3::Zero(), v_lag_ = Vec3::Zero();
  Vec3 dp_flow_ = Vec3::Zero();  // horizontal position error integrated from the flow coupling
};

// Seed of drone `id`'s estimator: its own stream, apart from every link's (derive_seed(s, id, id)
// names no link: there is no link from a drone to itself).
std::uint64_t estimator_seed(std::uint64_t scenario_seed, DroneId id);

}  // namespace swarmsim::agent
