#pragma once
// A sweep: the plan's runs through a RunOne, one CSV row per finished run, a summary per grid point.
// File formats: docs/STRESS.md.
#include <optional>
#include <string>
#include <vector>

#include "swarmsim/sweep/grid.hpp"
#include "swarmsim/sweep/pool.hpp"

namespace swarmsim::sweep {

// Results by run index (nullopt: not finished, e.g. after a stop).
using Results = std::vector<std::optional<RunResult>>;

// Every run of the plan in forked children (run_forked); on_done in completion order. Returns
// false if stopped.
bool run_sweep(const SweepPlan& plan, const RunOne& run, const PoolOptions& opt, const OnDone& on_done);
// The same runs one after the other in this process (run_here), in plan order.
void run_sequential(const SweepPlan& plan, const RunOne& run, const OnDone& on_done);

// sweep.csv: swept keys, seed, the verdict's status, whole, ticks_recorded, min_distance, min_distance_t,
// collided, the verdict's collisions, left_physics, beyond_actuator_limits, controller_degraded,
// under_resolved, safe, rms_modified_<id>_<axis> per flying drone and axis, max_tilt_deg, wall_time_s, error.
std::string csv_header(const SweepPlan& plan);
std::string csv_row(const SweepPlan& plan, std::size_t run, const RunResult& r);  // ends in '\n'

// summary.csv, one row per grid point with a finished run (a stopped sweep lists only those): swept
// keys, runs, failed, collided, p_collision with its Wilson 95 % interval (over the runs that did
// not fail), min_distance min / median / max, and the runs that left physics (unphysical), went beyond
// actuator limits, were not whole (incomplete) and were safe (sim::safe). O(runs + points).
std::string summary_csv(const SweepPlan& plan, const Results& results);

}  // namespace swarmsim::sweep
