#pragma once
// The inproc backend: every drone, controller and link in one process, no DDS. The oracle the
// distributed backend must equal, and the engine of sweeps.
#include <atomic>
#include <functional>
#include <string>

#include "swarmsim/scenario/scenario.hpp"
#include "swarmsim/sim/frame.hpp"
#include "swarmsim/sim/run_output.hpp"

namespace swarmsim::sim {

struct InprocOptions {
  bool record_trajectories = true;
  const std::atomic<bool>* stop = nullptr;        // set by a signal handler: the run throws Interrupted
  std::function<void(const TickFrame&)> on_frame;  // optional observer (tests, progress)
};

RunOutput run_inproc(const Scenario& s, const InprocOptions& opt = {});

}  // namespace swarmsim::sim
