#pragma once
// Runs scenarios in forked child processes, a few at a time, so that a run that crashes, aborts,
// throws or hangs becomes a `failed` result while the others go on.
#include <atomic>
#include <cstddef>
#include <functional>
#include <vector>

#include "swarmsim/sweep/run_result.hpp"

namespace swarmsim::sweep {

struct PoolOptions {
  int jobs = 1;                            // children at a time (>= 1)
  double timeout_s = 0.0;                  // per run, wall clock; <= 0: none
  const std::atomic<bool>* stop = nullptr; // when set: launch nothing more, kill the children, return
};

// Called in the calling process, in completion order.
using OnDone = std::function<void(std::size_t index, const RunResult& result)>;
// The scenario of run i, made when run i is launched (a sweep's runs are never all in memory).
using ScenarioAt = std::function<Scenario(std::size_t index)>;

// Runs run(runs[i]) for every i, each in its own child (fork; one pipe per child carries one
// encoded result line). A child killed by a signal, exiting without a result, or past the
// timeout (then SIGKILLed) gives ok = false with the reason in `error`. Children ignore SIGINT
// (the caller decides), die with the caller (PR_SET_PDEATHSIG) and write no core files.
// wall_time_s is launch to result. Returns false if stopped (unfinished runs are not reported).
// Throws std::runtime_error if a child cannot be started (the running ones are killed first).
bool run_forked(std::size_t n, const ScenarioAt& scenario, const RunOne& run, const PoolOptions& opt,
                const OnDone& on_done);
// The same with a run that is told its index (to name what it writes).
using RunAt = std::function<RunResult(std::size_t index, const Scenario& s)>;
bool run_forked_indexed(std::size_t n, const ScenarioAt& scenario, const RunAt& run, const PoolOptions& opt,
                        const OnDone& on_done);
bool run_forked(const std::vector<Scenario>& runs, const RunOne& run, const PoolOptions& opt, const OnDone& on_done);

// The same in this process (for the sequential reference and for debugging): an exception becomes
// ok = false, error "exception: WHAT", exactly as in a child.
RunResult run_here(const Scenario& s, const RunOne& run);

}  // namespace swarmsim::sweep
