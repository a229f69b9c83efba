#pragma once
// Trajectories: one row per drone per recorded control tick (docs/RESULTS.md). trajectories.csv
// (the default) has numbers in shortest round-trip form (std::to_chars), so equal runs give
// byte-identical files; trajectories.h5 has the same columns as one HDF5 table.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

#include "swarmsim/scenario/scenario.hpp"
#include "swarmsim/sim/frame.hpp"

namespace swarmsim::sim {

enum class TrajectoryFormat { csv, hdf5 };
TrajectoryFormat parse_trajectory_format(std::string_view name);  // "csv" | "hdf5"; throws std::invalid_argument
const char* trajectory_file_name(TrajectoryFormat f);              // trajectories.csv | trajectories.h5

// What is recorded: tick k when k % every == 0 (every >= 1), in `format`.
struct TrajectoryOptions {
  TrajectoryFormat format = TrajectoryFormat::csv;
  std::int64_t every = 1;
};

// Column names, in order (units in docs/RESULTS.md).
const char* trajectory_csv_header();

// About what the trajectory file takes: a CSV row is 499-515 bytes in the thesis scenarios
// (shortest round-trip numbers), an HDF5 row kHdf5RowBytes; one row per drone per recorded tick.
inline constexpr std::uint64_t kTypicalRowBytes = 500;
inline constexpr std::uint64_t kHdf5RowBytes = 220;  // 24 doubles, an int32 id, a 24-byte status
// HDF5 writes whole chunks of this many rows (about 0.9 MB: the first one even for a single row),
// and its superblock, object headers and chunk index take at most kHdf5OverheadBytes beside them.
inline constexpr std::uint64_t kHdf5ChunkRows = 4096;
inline constexpr std::uint64_t kHdf5OverheadBytes = 65536;
std::uint64_t trajectory_bytes_estimate(const Scenario& s, const TrajectoryOptions& o = {});

// Appends the rows of one frame to `out`.
void append_trajectory_rows(const TickFrame& f, std::string& out);

class Hdf5TrajectoryWriter;
class StreamedFile;

// Where a run's rows go as they are produced: kept in memory as CSV (tests), or streamed to a file
// in bounded memory (a day of 10 drones is about 60 GB of CSV). CSV: the header comes first.
class TrajectorySink {
 public:
  explicit TrajectorySink(std::int64_t every = 1);  // in memory, CSV: text()
  // Streamed to `file`, created exclusively (an existing file or symlink is an error). Throws
  // std::runtime_error naming the file and the reason.
  TrajectorySink(const std::filesystem::path& file, const TrajectoryOptions& o = {});
  ~TrajectorySink();
  TrajectorySink(const TrajectorySink&) = delete;
  TrajectorySink& operator=(const TrajectorySink&) = delete;

  // Records f if f.k % every == 0; throws std::runtime_error naming the file and the reason (a full disk).
  void add(const TickFrame& f);
  // Everything written and fsynced, the file closed and whole (HDF5: readable with what was recorded);
  // throws like add(). Called once, also for a run that failed mid-way.
  void finish();
  const std::string& text() const { return buf_; }  // CSV in memory: everything; streamed: the unflushed rest

 private:
  void flush();
  std::int64_t every_ = 1;
  std::unique_ptr<StreamedFile> file_;  // CSV streamed
  std::string buf_;
  std::unique_ptr<Hdf5TrajectoryWriter> h5_;
};

}  // namespace swarmsim::sim
