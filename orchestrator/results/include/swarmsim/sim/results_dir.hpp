#pragma once
// A results directory that appears whole or not at all: files are written into a staging
// directory beside the target (.NAME.partial-PID), which is renamed into place by commit().
// Destroying an uncommitted ResultsDir removes the staging directory; one left by a process that
// was killed (its pid no longer runs) is removed by the next ResultsDir in the same parent.
#include <sys/types.h>

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

namespace swarmsim::sim {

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
  std::filesystem::path staged(const std::string& name) const { return staging_ / name; }  // to stream into
  void commit();  // atomic rename staging -> final
  const std::filesystem::path& final_dir() const { return final_; }

 private:
  std::filesystem::path final_, staging_;
  bool committed_ = false;
};

// Removes every directory in `parent` of this user whose name `pid_of` maps to a pid (> 0, not this
// process's) that no longer runs: what a killed process left behind. pid_of returns 0 for other names.
void remove_abandoned_dirs(const std::filesystem::path& parent, const std::function<pid_t(const std::string&)>& pid_of);

// results/<scenario>-<backend>-<UTC yyyymmddThhmmss>-<pid>
std::string make_run_id(const std::string& scenario_name, const std::string& backend);

}  // namespace swarmsim::sim
