#pragma once
// A results directory that appears whole or not at all: files are written into a staging
// directory beside the target (.NAME.partial-PID.XXXXXX), which is renamed into place by commit().
// Destroying an uncommitted ResultsDir removes the staging directory. Its owner holds a lock on it
// (flock) for its life; one that nobody holds, left by a process that was killed, is removed by the
// next ResultsDir in the same parent, whatever pid namespace either runs in.
#include <sys/types.h>

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

namespace swarmsim::sim {

// Creates a directory of a new name from `templ` (as mkdtemp: its last six characters XXXXXX
// replaced), with `mode` under the umask, and holds an exclusive flock on it until destruction: the
// mark of a live owner, seen from any pid namespace sharing the file system. Throws
// std::runtime_error naming the directory.
class LockedDir {
 public:
  LockedDir(const std::filesystem::path& templ, mode_t mode);
  ~LockedDir();
  LockedDir(const LockedDir&) = delete;
  LockedDir& operator=(const LockedDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
};

class ResultsDir {
 public:
  // Throws std::runtime_error if `final_dir` exists or its parent cannot be written.
  explicit ResultsDir(std::filesystem::path final_dir);
  ~ResultsDir();
  ResultsDir(const ResultsDir&) = delete;
  ResultsDir& operator=(const ResultsDir&) = delete;

  // Writes (and fsyncs) one file into the staging directory; throws naming the file on failure.
  void write(const std::string& name, const std::string& content);
  // The same for content made in pieces: `produce` calls its argument with each piece in order.
  void write(const std::string& name, const std::function<void(const std::function<void(std::string_view)>&)>& produce);
  std::filesystem::path staged(const std::string& name) const { return staging_->path() / name; }  // to stream into
  void commit();  // atomic rename staging -> final
  const std::filesystem::path& final_dir() const { return final_; }

 private:
  std::filesystem::path final_;
  std::unique_ptr<LockedDir> staging_;  // locked until destruction
  bool committed_ = false;
};

// Seconds an unlocked directory must have been left unchanged before it counts as abandoned: its
// owner takes the lock microseconds after creating it.
inline constexpr int kAbandonedAfterS = 10;

// Removes every directory in `parent` of this user whose name `is_staging` accepts, that no process
// holds a lock on (flock, as LockedDir and ResultsDir take) and that has not changed for
// kAbandonedAfterS: what a killed process left behind.
void remove_abandoned_dirs(const std::filesystem::path& parent, const std::function<bool(const std::string&)>& is_staging);

// results/<scenario>-<backend>-<UTC yyyymmddThhmmss>-<pid>
std::string make_run_id(const std::string& scenario_name, const std::string& backend);

}  // namespace swarmsim::sim
