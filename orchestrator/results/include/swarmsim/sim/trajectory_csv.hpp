#pragma once
// trajectories.csv: one row per drone per control tick, numbers in shortest round-trip form
// (std::to_chars), so equal runs give byte-identical files.
#include <string>

#include "swarmsim/sim/frame.hpp"

namespace swarmsim::sim {

// Column names, in order (units in docs/RESULTS.md).
const char* trajectory_csv_header();

// Appends the rows of one frame to `out`.
void append_trajectory_rows(const TickFrame& f, std::string& out);

}  // namespace swarmsim::sim
