#pragma once
// The plant's work for one control tick, the same in every harness (inproc, lockstep, real time):
// every flying drone integrated over [t, t + tick) with the command that answered its state, through
// the actuator policy: limits (if the scenario enables them), and for a drone whose command did not
// come, its last command held for faults.command_hold_s of sim time, then motors off (docs/FAULTS.md).
// Then the plant's models if the scenario has them (plant_models.hpp): the motors' lag between the
// limited command and what acts on the body, and the gusts. Pure: the harness says which commands came.
#include <atomic>
#include <optional>
#include <vector>

#include "swarmsim/core/types.hpp"
#include "swarmsim/plant/plant_models.hpp"
#include "swarmsim/scenario/scenario.hpp"

namespace swarmsim::plant {

// The command clamped to the scenario's actuator limits (unchanged when they are off).
Command limited(const Scenario& s, const Command& u);

class PlantStep {
 public:
  explicit PlantStep(const Scenario& s);  // every flying drone at its initial state

  // Indices into s.drones of the drones it integrates (scenario order).
  const std::vector<std::size_t>& flying() const { return flying_; }
  // Drone s.drones[i]'s state now (W, B), and whether it rests on the ground.
  const DroneState& state(std::size_t i) const { return x_[i]; }
  bool on_ground(std::size_t i) const;
  // What drone i was commanded over the last tick after the policy and the limits (Command{} before
  // the first). With `motors`, the body felt this through the lag: actuator(i) is the lag's output now.
  const Command& applied(std::size_t i) const { return applied_[i]; }
  const Command& actuator(std::size_t i) const { return actuator_[i]; }
  // The gust acting on drone i over the last tick (zero without `gusts`).
  Disturbance gust(std::size_t i) const { return gusts_.empty() ? Disturbance{} : gusts_[i].value(); }

  // [t, t + tick) for every flying drone; answers[i]: the command that answered drone i's state of
  // this tick, or nullopt if none came (then the hold-then-motors-off policy). Indexed like s.drones.
  void step(double t, const std::vector<std::optional<Command>>& answers);
  // The same for flying()[begin, end) only: disjoint ranges may run at once on different threads.
  void step(double t, const std::vector<std::optional<Command>>& answers, std::size_t begin, std::size_t end);
  // True once any flying drone went a tick without its command.
  bool any_missed() const { return any_missed_.load(std::memory_order_relaxed); }

 private:
  const Scenario& s_;
  std::vector<std::size_t> flying_;
  std::vector<DroneState> x_;
  std::vector<Command> applied_;
  std::vector<Command> actuator_;     // the motors' lag state (= applied_ without `motors`)
  std::vector<GustProcess> gusts_;    // per drone (indexed like s.drones), empty without `gusts`
  std::vector<double> missing_since_;  // sim time of the first tick without a command, -1: none
  std::atomic<bool> any_missed_{false};
};

}  // namespace swarmsim::plant
