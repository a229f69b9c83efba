#pragma once
// A sweep's grid: axes `KEY=v1,v2,...`, their cartesian product, and the runs (grid point x seed).
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "swarmsim/scenario/scenario.hpp"

namespace swarmsim::sweep {

// Bad sweep input (key, value, seeds); what() = "KEY: REASON".
struct SweepError : std::runtime_error {
  SweepError(std::string key, const std::string& reason);
  std::string key;
};

struct Axis {
  std::string key;             // a sweep key (keys.hpp)
  std::vector<double> values;  // in the order given
};

// "KEY=v1,v2,..." -> Axis. Values are finite decimal numbers; throws SweepError naming the key.
Axis parse_axis(std::string_view arg);

// Cartesian product of the axes' values, one vector per grid point (values in axis order), the
// last axis varying fastest. No axes: one point with no values.
std::vector<std::vector<double>> expand_grid(const std::vector<Axis>& axes);

// One run of a sweep: grid point `point` (index into expand_grid) with run seed `seed`.
struct RunSpec {
  std::size_t point = 0;
  std::vector<double> values;
  std::uint64_t seed = 0;
  Scenario scenario;  // base with the point's values applied and seed set; validated
};

struct SweepPlan {
  std::vector<Axis> axes;
  std::vector<RunSpec> runs;          // point-major: point 0 seeds 0..N-1, point 1 ...
  std::vector<DroneId> flying_ids;    // columns of the per-drone results (scenario order)
  std::size_t points = 0;
};

// Every grid point x seeds base.seed + i (i = 0..seeds-1), each scenario validated. Throws
// SweepError for a duplicate or unknown key, a value the scenario or a link rejects (naming
// KEY=VALUE and the failed check), seeds < 1, or a run seed above 2^63 - 1.
SweepPlan make_plan(const Scenario& base, std::vector<Axis> axes, int seeds);

// The checks a run needs beyond apply_key: validate_scenario() and netem::check() of every link.
// Throws ScenarioError or std::invalid_argument ("links.default.KEY: REASON").
void validate_run(const Scenario& s);

// Shortest decimal text that reads back to `v` (CSV cells, messages).
std::string number_text(double v);

}  // namespace swarmsim::sweep
