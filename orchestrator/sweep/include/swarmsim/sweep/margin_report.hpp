#pragma once
// `swarm margin --out DIR`: the margins of a grid of scenarios as data (margin.json, margin.csv) and
// as a figure (margin.svg), values rounded to the tolerance. Formats: docs/STRESS.md.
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
// v rounded to `decimals` places, as the shortest text that reads back ("" for NaN).
std::string rounded_text(double v, int decimals);

std::string kind_name(MarginKind k);  // "found" | "at_or_below_lo" | "above_hi"

nlohmann::json margin_json(const MarginReport& r);
// One row per grid point: the grid keys, then key, kind, safe, collides, tol, lo, hi, seeds, runs, non_monotone.
std::string margin_csv(const MarginReport& r);
// The first grid axis along x, the margin (collides, with a bar down to safe) up, one series per
// combination of the other axes; a triangle at hi (up) or lo (down) for a margin beyond the interval.
std::string margin_svg(const MarginReport& r);

}  // namespace swarmsim::sweep
