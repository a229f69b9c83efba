#pragma once
// The check of an output directory before anything runs: a bad --out fails in milliseconds with
// the usage exit code, not after the whole run.
#include <stdlib.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>

namespace swarmsim::cli {

// The parent of a run's results directory and what named it ("--results-root", "SWARMSIM_RESULTS",
// "XDG_DATA_HOME", "HOME"), so that an error names what the user set.
struct ResultsRoot {
  std::string dir;   // "" if nothing names one
  std::string from;
};

// `given` (--results-root) if not empty, else $SWARMSIM_RESULTS, else $XDG_DATA_HOME/swarmsim/results
// (only an absolute one: the XDG Base Directory spec says a relative one is ignored), else
// ~/.local/share/swarmsim/results: outside any checkout of the repository wherever the command runs.
inline ResultsRoot results_root(const std::string& given) {
  if (!given.empty()) return {given, "--results-root"};
  for (const char* var : {"SWARMSIM_RESULTS", "XDG_DATA_HOME", "HOME"}) {
    const char* v = ::getenv(var);
    if (!v || !*v) continue;
    const std::string base(v), name(var);
    if (name == "SWARMSIM_RESULTS") return {base, name};
    if (name == "XDG_DATA_HOME" && base.front() != '/') continue;
    return {base + (name == "HOME" ? "/.local/share" : "") + "/swarmsim/results", name};
  }
  return {"", ""};
}
inline constexpr const char* kResultsRootHelp =
    "Parent of the default results directory (default: $SWARMSIM_RESULTS, else $XDG_DATA_HOME/swarmsim/results "
    "if absolute, else ~/.local/share/swarmsim/results)";

// `--out` as given, without a trailing separator or "/." (results/ts/ is results/ts).
inline std::filesystem::path normal_out_dir(const std::filesystem::path& given) {
  std::filesystem::path p = given.lexically_normal();
  if (p.filename().empty() && p.has_parent_path() && p != p.root_path()) p = p.parent_path();
  return p;
}

// Why `dir` cannot become a new output directory ("" if it can): it must not exist, and its
// nearest existing ancestor must be a directory this process can create a directory in (tried
// with a probe directory, removed at once). Nothing is left behind either way.
inline std::string out_dir_problem(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(dir, ec)) return "already exists (results are never overwritten)";
  if (fs::is_symlink(fs::symlink_status(dir, ec))) return "is a symlink (results are never written through one)";
  if (dir.filename().empty() || dir.filename() == "." || dir.filename() == "..")
    return "names no new directory (give its name, e.g. results/run1)";
  if (dir.filename().string().size() > 200)  // the staging name beside it adds ~20 bytes; NAME_MAX is 255
    return "has a name of " + std::to_string(dir.filename().string().size()) + " bytes (at most 200)";
  fs::path p = fs::absolute(dir, ec).parent_path();
  if (ec) return "cannot be resolved: " + ec.message() + " (was the working directory deleted?)";
  while (p.has_relative_path() && !fs::exists(p, ec)) p = p.parent_path();
  if (!fs::is_directory(p, ec)) return "cannot be created: '" + p.string() + "' is not a directory";
  std::string probe = (p / ".swarm-probe-XXXXXX").string();
  if (!::mkdtemp(probe.data())) return "cannot be created in '" + p.string() + "': " + std::strerror(errno);
  fs::remove(probe, ec);
  return "";
}

}  // namespace swarmsim::cli
