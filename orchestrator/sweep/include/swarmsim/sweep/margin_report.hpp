#pragma once
// `swarm margin --out DIR`: the margins of a grid of scenarios as data (margin.json, margin.csv) and
// as a figure (margin.svg). The brackets are the values run, exact; beside them, rounded to the
// tolerance the safe way (safe down, unsafe up). Formats: docs/STRESS.md.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "swarmsim/sweep/grid.hpp"
#include "swarmsim/sweep/margin.hpp"

namespace swarmsim::sweep {

// One grid point's margin (no --grid: one point with no values).
struct MarginPoint {
  std::vector<double> values;  // in the order of the axes
  MarginResult result;
};

struct MarginReport {
  std::string scenario;             // its name
  std::string scenario_file;
  std::vector<std::string> sets;    // --set KEY=VALUE as given
  MarginOptions options;
  std::uint64_t base_seed = 0;
  std::vector<Axis> axes;           // --grid
  std::vector<MarginPoint> points;  // expand_grid(axes) order
};

// Decimals that show a value known to within `tol`: the place of tol's leading digit (tol 0.005 -> 3,
// 0.01 -> 2, 0.25 -> 1, 1 or more -> 0).
int tol_decimals(double tol);
// The decimal that v's shortest text (the number the run was given) rounds to at `decimals` places,
// down (towards -inf) or up (towards +inf); "" for NaN. decimal_down(0.046875, 3) = "0.046",
// decimal_up(0.047, 3) = "0.047", decimal_up(0.0471, 3) = "0.048".
std::string decimal_down(double v, int decimals);
std::string decimal_up(double v, int decimals);

std::string kind_name(MarginKind k);  // "found" | "at_or_below_lo" | "above_hi"

nlohmann::json margin_json(const MarginReport& r);
// One row per grid point (columns: docs/STRESS.md): the grid keys, key, kind, the exact bracket
// and its rounding, the counts at its ends, the confirmation.
std::string margin_csv(const MarginReport& r);
// The first grid axis along x, the margin (unsafe, with a bar down to safe) up, one series per
// combination of the other axes; a triangle at hi (up) or lo (down) for a margin beyond the interval.
// Both axes span the data (the values plotted), not the search interval.
std::string margin_svg(const MarginReport& r);

}  // namespace swarmsim::sweep
