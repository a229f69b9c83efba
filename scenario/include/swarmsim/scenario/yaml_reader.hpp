#pragma once
// Strict reading of YAML maps: every key is either consumed or rejected, every error names
// file, line, column and the full key path. Used by the scenario parser and the links parser.
#include <yaml-cpp/yaml.h>

#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "swarmsim/core/types.hpp"

namespace swarmsim {

// Thrown for any invalid scenario input; what() = "FILE:LINE:COL: KEY: REASON" (line 0: unknown).
struct ScenarioError : std::runtime_error {
  ScenarioError(std::string file, int line, int column, std::string key, const std::string& reason);
  std::string file;
  int line;  // 1-based, 0 if unknown
  std::string key;
};

// Nodes a document may have with every alias expanded: far above any scenario (a drone is ~40 nodes),
// far below an alias bomb's 9^k (which would never finish).
inline constexpr std::size_t kMaxYamlNodes = 1'000'000;

// YAML text (a scenario file, or a `--set` VALUE whose key path is `at`) -> its document, with the
// checks every document gets: a syntax error or nesting beyond the parser's depth limit at its line,
// a key written twice in one map (yaml-cpp keeps the first), more than kMaxYamlNodes nodes. Throws
// ScenarioError naming `file` and the key path (`at` + the path inside the text).
YAML::Node parse_yaml_document(const std::string& text, const std::string& file, const std::string& at);

// `text` on one line for a message: control bytes as \n, \t, \xHH, at most `max` bytes (then
// "... (N bytes)").
std::string printable(const std::string& text, std::size_t max);

// A map node at `path` (e.g. "drones[1].gains") of `file`.
class YamlMap {
 public:
  YamlMap(const YAML::Node& node, std::string file, std::string path);

  bool has(const std::string& key) const;
  std::string key_path(const std::string& key) const;
  [[noreturn]] void fail(const std::string& key, const std::string& reason) const;
  [[noreturn]] void fail_at(const YAML::Node& n, const std::string& key, const std::string& reason) const;

  // Finite number; throws if missing (no default), not a number, non-finite or out of [lo, hi].
  double number(const std::string& key, std::optional<double> def = std::nullopt,
                double lo = -1e300, double hi = 1e300);
  std::int64_t integer(const std::string& key, std::optional<std::int64_t> def = std::nullopt,
                       std::int64_t lo = INT64_MIN, std::int64_t hi = INT64_MAX);
  std::string string(const std::string& key, std::optional<std::string> def = std::nullopt);
  std::string choice(const std::string& key, const std::vector<std::string>& allowed,
                     std::optional<std::string> def = std::nullopt);
  bool boolean(const std::string& key, std::optional<bool> def = std::nullopt);
  Vec3 vec3(const std::string& key, std::optional<Vec3> def = std::nullopt);
  std::vector<double> numbers(const std::string& key, std::size_t n);

  // Sub-nodes (marked consumed); map() returns a strict reader of a nested map.
  YAML::Node node(const std::string& key);
  YamlMap map(const std::string& key);
  const YAML::Node& self() const { return node_; }
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }

  // Rejects every key that was not read (call at the end of each map).
  void finish() const;

 private:
  YAML::Node get(const std::string& key) const;
  YAML::Node node_;
  std::string file_;
  std::string path_;
  mutable std::set<std::string> used_;
};

}  // namespace swarmsim
