#pragma once
// trajectories.csv: one row per drone per control tick, numbers in shortest round-trip form
// (std::to_chars), so equal runs give byte-identical files.
#include <cstdint>
#include <filesystem>
#include <string>

#include "swarmsim/scenario/scenario.hpp"
#include "swarmsim/sim/frame.hpp"

namespace swarmsim::sim {

// Column names, in order (units in docs/RESULTS.md).
const char* trajectory_csv_header();

// About what trajectories.csv takes: a row is 499-515 bytes in the thesis scenarios (shortest
// round-trip numbers), one row per drone per tick.
inline constexpr std::uint64_t kTypicalRowBytes = 500;
std::uint64_t trajectory_bytes_estimate(const Scenario& s);

// Appends the rows of one frame to `out`.
void append_trajectory_rows(const TickFrame& f, std::string& out);

// Where a run's rows go as they are produced: kept in memory (tests), or streamed to a file in
// bounded memory (a day of 10 drones is about 60 GB of CSV). The header comes first.
class TrajectorySink {
 public:
  TrajectorySink();  // in memory: text()
  // Streamed to `file`, created exclusively (an existing file or symlink is an error). Throws
  // std::runtime_error naming the file and the reason.
  explicit TrajectorySink(const std::filesystem::path& file);
  ~TrajectorySink();
  TrajectorySink(const TrajectorySink&) = delete;
  TrajectorySink& operator=(const TrajectorySink&) = delete;

  void add(const TickFrame& f);  // throws std::runtime_error naming the file and the reason (a full disk)
  void finish();                 // flushed and fsynced; throws like add()
  const std::string& text() const { return buf_; }  // in memory: everything; streamed: the unflushed rest

 private:
  void flush();
  std::filesystem::path file_;
  int fd_ = -1;
  std::string buf_;
};

}  // namespace swarmsim::sim
