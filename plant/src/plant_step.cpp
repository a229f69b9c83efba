#include "swarmsim/plant/plant_step.hpp"

#include "swarmsim/plant/dynamics.hpp"
#include "swarmsim/plant/point_mass.hpp"
#include "swarmsim/scenario/setup.hpp"

namespace swarmsim::plant {

Command limited(const Scenario& s, const Command& u) {
  if (!s.limits.enabled) return u;
  return saturate(u, CommandLimits{s.limits.f_min_N, s.limits.f_max_N, s.limits.tau_max_Nm});
}

PlantStep::PlantStep(const Scenario& s)
    : s_(s), flying_(flying_indices(s)), x_(s.drones.size()), applied_(s.drones.size()),
      missing_since_(s.drones.size(), -1.0) {
  for (std::size_t i : flying_) x_[i] = s.drones[i].initial;
}

bool PlantStep::on_ground(std::size_t i) const {
  return !is_point_mass(s_.model.plant) && resting_on_ground(x_[i], applied_[i], s_.drones[i].body);
}

void PlantStep::step(double t, const std::vector<std::optional<Command>>& answers) {
  step(t, answers, 0, flying_.size());
}

void PlantStep::step(double t, const std::vector<std::optional<Command>>& answers, std::size_t begin, std::size_t end) {
  const int n = substeps_per_tick(s_);
  const double h = tick_s(s_) / n;
  const bool point_mass = is_point_mass(s_.model.plant);
  for (std::size_t f = begin; f < end; ++f) {
    const std::size_t i = flying_[f];
    if (answers[i]) {
      applied_[i] = limited(s_, *answers[i]);
      missing_since_[i] = -1.0;
    } else {  // the last command held for command_hold_s of sim time, then motors off
      any_missed_.store(true, std::memory_order_relaxed);
      if (missing_since_[i] < 0) missing_since_[i] = t;
      if (t - missing_since_[i] >= s_.faults.command_hold_s) applied_[i] = Command{};
    }
    if (point_mass) {  // exact over the whole tick: substeps would change nothing but the rounding
      x_[i] = point_mass_step(x_[i], point_mass_input(applied_[i]), tick_s(s_), s_.model.plant);
      continue;
    }
    for (int m = 0; m < n; ++m) x_[i] = rk4_step(x_[i], applied_[i], h, s_.drones[i].body);  // (3.76), RK4 substeps
  }
}

}  // namespace swarmsim::plant
