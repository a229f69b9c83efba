#pragma once
// What one run of a sweep reports, how it is carried from a child process, and the seam where a
// backend plugs in (RunOne).
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "swarmsim/scenario/scenario.hpp"
#include "swarmsim/sim/verdict.hpp"

namespace swarmsim::sweep {

struct DroneRms {
  DroneId id = 0;
  double x = 0.0, y = 0.0, z = 0.0;  // (4.15) (1/Dt) sqrt(sum_k p_e,k^2) per axis [m/s]; not an RMS
  bool operator==(const DroneRms&) const = default;
};

struct RunResult {
  bool ok = false;
  std::string error;  // why it failed: "signal SIGSEGV (...)", "exception: ...", "timeout after 600 s"
  double min_distance = std::numeric_limits<double>::quiet_NaN();  // min d_ij over pairs and ticks [m]; NaN: one drone
  double min_distance_t = std::numeric_limits<double>::quiet_NaN(); // when it occurred [s]
  sim::RunVerdict verdict;            // the run's verdict (metrics.json "verdict"); meaningful when ok
  std::vector<DroneRms> rms_modified; // per flying drone, scenario order
  double max_tilt_deg = 0.0;          // over all flying drones
  double wall_time_s = 0.0;           // launch to result, as measured by the caller
  std::string kept_dir;               // a results directory the run wrote (swarm sweep --keep), else ""
  bool collided() const { return verdict.collisions > 0; }
  bool safe() const { return ok && sim::safe(verdict); }  // whole, no collision, nothing that left physics
};

// One run of a scenario by some backend. Runs in a child process under run_forked(); may throw
// (the run is then `failed` with the exception's text).
using RunOne = std::function<RunResult(const Scenario&)>;

// The figures of a metrics.json (docs/RESULTS.md) as a RunResult (ok, wall_time_s left 0).
RunResult result_from_metrics(const nlohmann::json& metrics);

// The inproc backend without trajectories.
RunResult run_inproc_one(const Scenario& s);

// The RunOne registered under `name` ("inproc" always is); an empty function if none is. The
// dds backend plugs in with register_backend("dds", ...) once it exists.
RunOne find_backend(std::string_view name);
void register_backend(std::string name, RunOne run);

// One line of JSON (no newline inside), and back; decode throws std::runtime_error if malformed.
std::string encode(const RunResult& r);
RunResult decode(std::string_view line);

}  // namespace swarmsim::sweep
