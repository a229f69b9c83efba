#pragma once
// A sweep's grid: axes `KEY=v1,v2,...`, their cartesian product, and the runs (grid point x seed).
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "swarmsim/scenario/scenario.hpp"

namespace swarmsim::sweep {

// The most runs one sweep, or one margin's first batch or confirmation, may hold (their results are
// kept in memory: about 300 bytes each).
inline constexpr std::size_t kMaxRuns = 1'000'000;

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

// The runs of a plan, point-major (point 0 seeds 0..N-1, point 1 ...), each made when it is asked
// for: a plan holds one scenario, not one per run.
class PlanRuns {
 public:
  PlanRuns() = default;
  PlanRuns(Scenario base, std::vector<Axis> axes, int seeds);
  std::size_t size() const { return points_ * seeds_; }
  bool empty() const { return size() == 0; }
  RunSpec at(std::size_t i) const;  // throws std::out_of_range past size()
  RunSpec operator[](std::size_t i) const { return at(i); }
  RunSpec front() const { return at(0); }
  std::size_t point_of(std::size_t i) const { return i / seeds_; }
  std::vector<double> values_of_point(std::size_t point) const;  // the last axis varying fastest

 private:
  Scenario base_;
  std::vector<Axis> axes_;
  std::size_t seeds_ = 1, points_ = 0;
};

struct SweepPlan {
  std::vector<Axis> axes;
  PlanRuns runs;
  std::vector<DroneId> flying_ids;    // columns of the per-drone results (scenario order)
  std::size_t points = 0;
};

// Every grid point x seeds base.seed + i (i = 0..seeds-1), each scenario validated. Throws
// SweepError for a duplicate or unknown key, a value the scenario or a link rejects (naming
// KEY=VALUE and the failed check), seeds < 1, a run seed above 2^63 - 1, or more than kMaxRuns runs.
SweepPlan make_plan(const Scenario& base, std::vector<Axis> axes, int seeds);

// The checks a run needs beyond apply_key: validate_scenario() and netem::check() of every link.
// Throws ScenarioError or std::invalid_argument ("links.default.KEY: REASON").
void validate_run(const Scenario& s);

// Shortest decimal text that reads back to `v` (CSV cells, messages).
std::string number_text(double v);

}  // namespace swarmsim::sweep
