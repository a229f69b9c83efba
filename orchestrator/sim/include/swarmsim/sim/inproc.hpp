#pragma once
// The inproc backend: every drone, controller and link in one process, no DDS. The oracle the
// distributed backend must equal, and the engine of sweeps.
#include <atomic>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "swarmsim/scenario/scenario.hpp"
#include "swarmsim/sim/frame.hpp"

namespace swarmsim::sim {

struct RunOutput {
  std::string trajectories_csv;  // empty unless recorded
  nlohmann::json metrics;
  nlohmann::json links;          // links.json
};

struct InprocOptions {
  bool record_trajectories = true;
  const std::atomic<bool>* stop = nullptr;        // set by a signal handler: the run throws Interrupted
  std::function<void(const TickFrame&)> on_frame;  // optional observer (tests, progress)
};

// A run that could not go on (dds: the plant died): `partial` holds every tick recorded before, and
// metrics that say so; the caller writes it whole, marked failed, and exits non-zero.
struct RunFailed : std::runtime_error {
  RunFailed(const std::string& why, RunOutput recorded) : std::runtime_error(why), partial(std::move(recorded)) {}
  RunOutput partial;
};

struct Interrupted : std::runtime_error {
  Interrupted() : std::runtime_error("run interrupted") {}
};

RunOutput run_inproc(const Scenario& s, const InprocOptions& opt = {});

}  // namespace swarmsim::sim
