#pragma once
// A results file written in pieces as a run goes (trajectories.csv, link_record.csv): created
// exclusively (an existing file or symlink is an error), whole once finish() returned.
#include <cstddef>
#include <filesystem>
#include <string_view>

namespace swarmsim::sim {

inline constexpr std::size_t kStreamPieceBytes = std::size_t{4} << 20;  // written in 4 MiB pieces

class StreamedFile {
 public:
  explicit StreamedFile(std::filesystem::path file);  // throws std::runtime_error naming the file
  ~StreamedFile();
  StreamedFile(const StreamedFile&) = delete;
  StreamedFile& operator=(const StreamedFile&) = delete;

  void write(std::string_view bytes);  // all of it, or throws naming the file and the reason (a full disk)
  void finish();                       // fsync and close, or throws; later calls do nothing
  const std::filesystem::path& path() const { return file_; }

 private:
  std::filesystem::path file_;
  int fd_ = -1;
};

}  // namespace swarmsim::sim
