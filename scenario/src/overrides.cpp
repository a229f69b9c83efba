#include "swarmsim/scenario/overrides.hpp"

#include <algorithm>
#include <charconv>

#include "scenario_load.hpp"

namespace swarmsim {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& reason) {
  throw ScenarioError("--set", 0, 0, path, reason);
}

// A copy of `n` without marks (the value has no line in the scenario file, so none is reported), every
// alias expanded into a copy of its own, each scalar's tag kept (a quoted "5" stays a string).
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
  if (n.IsScalar()) {
    YAML::Node out(n.Scalar());
    out.SetTag(n.Tag());
    return out;
  }
  return YAML::Node(YAML::NodeType::Null);
}

// How many times `target` is reached from `n` (an alias reaches its anchor's node again).
std::size_t uses(const YAML::Node& n, const YAML::Node& target) {
  if (n.is(target)) return 1;  // what is inside it is reached through it
  std::size_t count = 0;
  if (n.IsMap())
    for (const auto& kv : n) count += uses(kv.second, target);
  else if (n.IsSequence())
    for (const auto& e : n) count += uses(e, target);
  return count;
}

// `child` (the entry `key` or `index` of `parent`) made its own, if an anchor shares it: `parent`
// rebuilt with a copy in its place, so that setting inside it changes no other use of the anchor.
// `parent` is not shared itself (the walk from the root makes each node on the path its own first).
YAML::Node own(const YAML::Node& doc, YAML::Node& parent, const std::string& key, std::size_t index) {
  const YAML::Node child = parent.IsMap() ? parent[key] : parent[index];
  if (!child || uses(doc, child) < 2) return child;
  YAML::Node rebuilt(parent.Type());
  if (parent.IsMap()) {
    for (const auto& kv : parent)  // force_insert keeps the other entries' nodes, and the order
      rebuilt.force_insert(kv.first, kv.first.Scalar() == key ? unmarked(child) : kv.second);
  } else {
    for (std::size_t i = 0; i < parent.size(); ++i) rebuilt.push_back(i == index ? unmarked(child) : parent[i]);
  }
  parent = rebuilt;  // parent is not shared: this changes only its one use
  return parent.IsMap() ? parent[key] : parent[index];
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
      YAML::Node next = own(doc, cur, "", i);
      if (last) {
        next = value;
        return;
      }
      cur.reset(next);
      continue;
    }
    if (!cur.IsMap() && !(cur.IsNull() && !at.empty()))
      fail(o.path, (at.empty() ? "the document" : at) + " is " +
                       (cur.IsSequence() ? "a list" : "'" + printable(cur.Scalar(), 80) + "'") + ", not a map: set " +
                       (at.empty() ? "it" : at) + " whole");
    at += (at.empty() ? "" : ".") + p;
    if (last) {
      own(doc, cur, p, 0);
      cur[p] = value;
      return;
    }
    if (!cur[p]) cur[p] = YAML::Node(YAML::NodeType::Map);
    YAML::Node next = own(doc, cur, p, 0);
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
