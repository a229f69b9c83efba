#pragma once
// A results directory (docs/RESULTS.md) read back for `swarm view` and `swarm export`: the columns
// they draw, every stride-th tick, as one JSON document ("swarmsim.view/1", docs/VIEW.md).
#include <cstdint>
#include <filesystem>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace swarmsim::cli {

// A file of the directory is missing or malformed; the message names it (exit 2).
struct RunDataError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// stride: every stride-th row tick of trajectories.csv; 0: every one up to kViewFrames frames, else the
// smallest stride that keeps to it.
// for_export: also, at full precision, qw..qz ("q") and p_e ("pe_xyz") per drone where trajectories.csv has them.
inline constexpr std::int64_t kViewFrames = 6000;
nlohmann::json read_run_data(const std::filesystem::path& dir, std::int64_t stride, bool for_export);

}  // namespace swarmsim::cli
