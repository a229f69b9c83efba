#include "swarmsim/scenario/overrides.hpp"

#include <algorithm>
#include <charconv>

#include "scenario_load.hpp"

namespace swarmsim {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& reason) {
  throw ScenarioError("--set", 0, 0, path, reason);
}

// A copy of `n` without marks: the value has no line in the scenario file, so none is reported.
YAML::Node unmarked(const YAML::Node& n) {
  if (n.IsMap()) {
    YAML::Node out(YAML::NodeType::Map);
    for (const auto& kv : n) out[kv.first.Scalar()] = unmarked(kv.second);
    return out;
  }
  if (n.IsSequence()) {
    YAML::Node out(YAML::NodeType::Sequence);
    for (const auto& e : n) out.push_back(unmarked(e));
    return out;
  }
  if (n.IsScalar()) return YAML::Node(n.Scalar());
  return YAML::Node(YAML::NodeType::Null);
}

// "a.b[2].c" -> {"a", "b", "[2]", "c"}.
std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> parts;
  const std::size_t n = path.size();
  std::size_t i = 0;
  while (i < n) {
    std::size_t end = 0;
    if (path[i] == '[') {
      if (parts.empty()) fail(path, "malformed key path (the document is a map: start with a name)");
      end = path.find(']', i);
      if (end == std::string::npos) fail(path, "malformed key path (a '[' without ']')");
      ++end;
    } else {
      end = std::min(path.find_first_of(".[]", i), n);
      if (end == i) fail(path, "malformed key path (an empty name at byte " + std::to_string(i) + ")");
    }
    parts.push_back(path.substr(i, end - i));
    i = end;
    if (i < n && path[i] == '.') {
      if (++i == n) fail(path, "malformed key path (ends in '.')");
    } else if (i < n && path[i] != '[') {
      fail(path, "malformed key path (expected '.' or '[' at byte " + std::to_string(i) + ")");
    }
  }
  if (parts.empty()) fail(path, "empty key");
  return parts;
}

void set_path(YAML::Node& doc, const PathOverride& o) {
  if (o.value.find_first_not_of(" \t") == std::string::npos) fail(o.path, "no value after '='");
  const YAML::Node value = unmarked(parse_yaml_document(o.value, "--set", o.path));
  const std::vector<std::string> parts = split_path(o.path);
  YAML::Node cur = doc;
  std::string at;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const std::string& p = parts[k];
    const bool last = k + 1 == parts.size();
    if (p.front() == '[') {
      const std::string digits = p.substr(1, p.size() - 2);
      std::size_t i = 0;
      const auto r = std::from_chars(digits.data(), digits.data() + digits.size(), i);
      if (digits.empty() || r.ec != std::errc() || r.ptr != digits.data() + digits.size())
        fail(o.path, "'" + p + "' is not a list index (a number from 0)");
      if (!cur.IsSequence()) fail(o.path, (at.empty() ? "<root>" : at) + " is not a list");
      if (i >= cur.size())
        fail(o.path, at + " has " + std::to_string(cur.size()) + " entries: no index " + std::to_string(i));
      at += p;
      if (last) {
        cur[i] = value;
        return;
      }
      YAML::Node next = cur[i];
      cur.reset(next);
      continue;
    }
    if (!cur.IsMap() && !(cur.IsNull() && !at.empty()))
      fail(o.path, (at.empty() ? "the document" : at) + " is " +
                       (cur.IsSequence() ? "a list" : "'" + printable(cur.Scalar(), 80) + "'") + ", not a map: set " +
                       (at.empty() ? "it" : at) + " whole");
    at += (at.empty() ? "" : ".") + p;
    if (last) {
      cur[p] = value;
      return;
    }
    if (!cur[p]) cur[p] = YAML::Node(YAML::NodeType::Map);
    YAML::Node next = cur[p];
    cur.reset(next);
  }
}

}  // namespace

void apply_path_overrides(YAML::Node& doc, const std::vector<PathOverride>& overrides) {
  for (const PathOverride& o : overrides) set_path(doc, o);
}

Scenario load_scenario_file(const std::string& path, const std::vector<PathOverride>& overrides) {
  return detail::load_scenario_file(path, [&overrides](YAML::Node& doc) { apply_path_overrides(doc, overrides); });
}

}  // namespace swarmsim
