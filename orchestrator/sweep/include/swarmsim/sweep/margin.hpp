#pragma once
// `swarm margin`: bisection for the smallest value of one sweep key at which a scenario is first not
// safe (RunResult::safe(): it collided, left physics or is not whole). Assumes that for each seed
// "not safe" is monotone in the key; then runs every seed at every value any seed ran, and reports
// each place where that table contradicts the assumption (docs/STRESS.md).
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "swarmsim/sweep/pool.hpp"
#include "swarmsim/sweep/run_result.hpp"
#include "swarmsim/sweep/stats.hpp"

namespace swarmsim::sweep {

struct MarginOptions {
  std::string key;   // any sweep key (keys.hpp); an integer key (send_every) is bisected in whole numbers
  double lo = 0.0;   // search interval [lo, hi], lo < hi
  double hi = 1.0;
  double tol = 0.01; // final bracket width (> 0), in the key's unit; at least 1 for an integer key
  int probes = 3;    // interior points evaluated evenly before bisecting (>= 0): find the first
                     // transition and expose non-monotone behaviour between them
  int seeds = 1;     // run seeds base.seed + 0..seeds-1
  int confirm = 0;   // fresh seeds base.seed + seeds + 0..confirm-1 run at `safe` afterwards (0: none)
};

enum class MarginKind {
  found,          // every seed safe at every run value <= `safe`, some seed not at `unsafe`, unsafe - safe <= tol
  at_or_below_lo, // some seed is not safe at lo already: the margin is <= lo
  above_hi,       // every seed safe at every run value up to hi: the margin is > hi
};

// How the runs at one value were counted: each once, by its verdict's status;
// beyond_actuator_limits counts the runs with such an episode whatever their status (not unsafe).
struct RunCounts {
  std::int64_t runs = 0, ok = 0, collided = 0, unphysical = 0, incomplete = 0, failed = 0;
  std::int64_t beyond_actuator_limits = 0;
  std::int64_t unsafe() const { return runs - ok; }
};

struct ValueCounts {
  double value = 0.0;
  RunCounts counts;
};

struct SeedMargin {
  std::uint64_t seed = 0;
  MarginKind kind = MarginKind::found;
  double safe = std::numeric_limits<double>::quiet_NaN();    // largest run value with this seed safe at it and every one below
  double unsafe = std::numeric_limits<double>::quiet_NaN();  // the next run value (not safe)
};

// A place where the unsafe count falls as the value grows: between adjacent run values below < above.
struct NonMonotone {
  double below = 0.0, above = 0.0;
  std::optional<std::uint64_t> seed;       // one seed not safe at `below`, safe at `above`; nullopt: the count
  std::int64_t unsafe_below = 0, unsafe_above = 0;  // seeds not safe at each (the count; 1 and 0 for a seed)
  std::string text;                        // one sentence
};

// The confirmation sweep at the safe value: P(not safe) with its Wilson 95 % interval.
struct Confirmation {
  double value = 0.0;
  std::uint64_t first_seed = 0;
  RunCounts counts;
  double p_unsafe = 0.0;
  Interval wilson95;
};

struct MarginResult {
  std::vector<SeedMargin> per_seed;
  // Over all seeds: both ends are values that were run, by every seed.
  MarginKind kind = MarginKind::found;
  double safe = std::numeric_limits<double>::quiet_NaN();
  double unsafe = std::numeric_limits<double>::quiet_NaN();
  std::vector<ValueCounts> table;          // every run value, ascending; every seed ran at each
  std::vector<NonMonotone> non_monotone;   // every fall of a seed's or of the count's unsafe runs
  std::optional<Confirmation> confirmation;
  std::size_t runs = 0;                    // scenario runs made
  const RunCounts* counts_at(double v) const;  // the table row of a run value, nullptr if none
};

// Runs n scenarios (in any way: forked, in process) and returns their results in order; scenario(i)
// makes the i-th when it is needed.
using RunBatch = std::function<std::vector<RunResult>(std::size_t n, const ScenarioAt& scenario)>;

// Throws SweepError for a bad key, interval, tol, probes, seeds, confirm or an invalid value
// (a fractional lo or hi for an integer key), and std::runtime_error naming KEY=VALUE and the seed if
// a run fails (crash, timeout: no verdict).
MarginResult find_margin(const Scenario& base, const MarginOptions& opt, const RunBatch& batch);

}  // namespace swarmsim::sweep
