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
  std::int64_t collisions = 0;        // collision episodes (d_ij < 2 r)
  std::int64_t unphysical = 0;        // sanity episodes (flip, thrust beyond the body, ground strike, ...)
  // The run's verdict as sweeps and margins read it (read_verdict):
  std::string status;                      // "ok" | "collided" | "unphysical" | "incomplete" | "failed"
  bool whole = true;                       // every planned tick recorded, no process lost
  std::int64_t left_physics = 0;           // episodes of states that left physics (flip, non-finite, ...)
  std::int64_t beyond_actuator_limits = 0; // episodes of thrust demand beyond the body's bound (not unsafe)
  std::vector<DroneRms> rms_modified; // per flying drone, scenario order
  double max_tilt_deg = 0.0;          // over all flying drones
  double wall_time_s = 0.0;           // launch to result, as measured by the caller
  std::string kept_dir;               // a results directory the run wrote (swarm sweep --keep), else ""
  bool collided() const { return collisions > 0; }
  bool sane() const { return unphysical == 0; }
  // Safe for sweeps and margins: the run finished, is whole, did not collide and stayed physical.
  bool safe() const { return ok && whole && collisions == 0 && left_physics == 0; }
};

// The verdict fields of a RunResult (status, whole, collisions, left_physics, beyond_actuator_limits)
// from a metrics.json; throws std::runtime_error naming a missing key.
void read_verdict(const nlohmann::json& metrics, RunResult& r);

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
