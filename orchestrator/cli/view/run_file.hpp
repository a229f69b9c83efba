#pragma once
// One file of a results directory opened for `swarm view` / `swarm export` under the scenario loader's
// rules: a regular file in the directory itself (a symbolic link, FIFO or device is refused, never
// followed or waited on), at most a bound of bytes, lines at most a bound long. Errors name the file.
#include <cstddef>
#include <filesystem>
#include <string>

#include "run_data.hpp"

namespace swarmsim::cli {

inline constexpr std::size_t kMaxRunJsonBytes = std::size_t{256} << 20;  // metrics.json, links.json
inline constexpr std::size_t kMaxRunLineBytes = std::size_t{1} << 20;    // a line of a .csv

class RunFile {
 public:
  // Throws RunDataError naming `path` if it is missing, a symbolic link, not a regular file, or larger
  // than max_bytes (0: no bound on the size, which a regular file has anyway).
  RunFile(const std::filesystem::path& path, std::size_t max_bytes);
  ~RunFile();
  RunFile(const RunFile&) = delete;
  RunFile& operator=(const RunFile&) = delete;

  // Whether `path` names something (a dangling symbolic link counts, so it is refused, not skipped).
  static bool present(const std::filesystem::path& path);

  const std::filesystem::path& path() const { return path_; }
  // The whole file (at most max_bytes: it is read with that limit even if it grows meanwhile).
  std::string read_all();
  // The next line without its '\n'; false at the end. Throws on a line longer than kMaxRunLineBytes.
  bool next_line(std::string& line);

 private:
  bool fill();
  std::filesystem::path path_;
  std::size_t max_bytes_;
  int fd_ = -1;
  std::string buf_;
  std::size_t pos_ = 0;
  bool eof_ = false;
};

}  // namespace swarmsim::cli
