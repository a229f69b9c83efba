#pragma once
// `swarm margin`: bisection for the smallest value of one sweep key at which a scenario first
// collides. Assumes that for each seed "collides" is monotone in the key (false below a threshold,
// true from it on); checks that assumption where the evaluated points allow (docs/STRESS.md).
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "swarmsim/sweep/run_result.hpp"

namespace swarmsim::sweep {

struct MarginOptions {
  std::string key;   // any sweep key (keys.hpp)
  double lo = 0.0;   // search interval [lo, hi], lo < hi
  double hi = 1.0;
  double tol = 0.01; // final bracket width (> 0), in the key's unit
  int probes = 3;    // interior points evaluated evenly before bisecting (>= 0): find the first
                     // transition and expose non-monotone behaviour between them
  int seeds = 1;     // run seeds base.seed + 0..seeds-1
};

enum class MarginKind {
  found,          // no collision at `safe`, a collision at `collides`, collides - safe <= tol
  at_or_below_lo, // it already collides at lo: the margin is <= lo
  above_hi,       // no collision up to hi: the margin is > hi
};

struct SeedMargin {
  std::uint64_t seed = 0;
  MarginKind kind = MarginKind::found;
  double safe = std::numeric_limits<double>::quiet_NaN();      // largest value shown not to collide below the threshold
  double collides = std::numeric_limits<double>::quiet_NaN();  // smallest value shown to collide
};

struct MarginResult {
  std::vector<SeedMargin> per_seed;
  // "Collides" = any seed collides: under the assumption, the threshold is the smallest per-seed one.
  MarginKind kind = MarginKind::found;
  double safe = std::numeric_limits<double>::quiet_NaN();
  double collides = std::numeric_limits<double>::quiet_NaN();
  std::vector<std::string> violations;  // evidence against monotonicity, one sentence each
  std::size_t runs = 0;                 // scenario runs made
};

// Runs a batch of scenarios (in any way: forked, in process) and returns their results in order.
using RunBatch = std::function<std::vector<RunResult>(const std::vector<Scenario>&)>;

// Throws SweepError for a bad key, interval, tol, probes, seeds or an invalid value, and
// std::runtime_error naming KEY=VALUE and the seed if a run fails.
MarginResult find_margin(const Scenario& base, const MarginOptions& opt, const RunBatch& batch);

}  // namespace swarmsim::sweep
