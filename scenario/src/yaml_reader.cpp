#include "swarmsim/scenario/yaml_reader.hpp"

#include <yaml-cpp/depthguard.h>

#include <cmath>
#include <map>
#include <sstream>

namespace swarmsim {

// File text quoted in a message stays on one line and readable (a megabyte-long key or value is cut).
std::string printable(const std::string& text, std::size_t max) {
  std::string out;
  for (std::size_t i = 0; i < text.size() && i < max; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\n') out += "\\n";
    else if (c == '\t') out += "\\t";
    else if (c < 0x20 || c == 0x7f) {
      const char* hex = "0123456789abcdef";
      out += std::string("\\x") + hex[c >> 4] + hex[c & 15];
    } else out += text[i];
  }
  if (text.size() > max) out += "... (" + std::to_string(text.size()) + " bytes)";
  return out;
}

namespace {

std::string format(const std::string& file, int line, int col, const std::string& key,
                   const std::string& reason) {
  std::ostringstream os;
  os << (file.empty() ? "<scenario>" : printable(file, 4096));
  if (line > 0) os << ':' << line << ':' << col;
  os << ": " << (key.empty() ? "<root>" : printable(key, 200)) << ": " << printable(reason, 600);
  return os.str();
}
int line_of(const YAML::Node& n) { return n.Mark().line >= 0 ? n.Mark().line + 1 : 0; }
int col_of(const YAML::Node& n) { return n.Mark().column >= 0 ? n.Mark().column + 1 : 0; }

// How a scalar that is not a plain one was written, for the message: "'5' in quotes", "'5' tagged !!str".
std::string written(const YAML::Node& n) {
  const std::string v = "'" + printable(n.Scalar(), 80) + "'";
  if (n.Tag() == "!") return v + " in quotes";
  if (n.Tag() == "?") return v;
  const std::string core = "tag:yaml.org,2002:";
  return v + " tagged " + (n.Tag().rfind(core, 0) == 0 ? "!!" + n.Tag().substr(core.size()) : printable(n.Tag(), 80));
}

// A number as the YAML 1.2 core schema writes one: plain (no quotes, no tag), decimal digits with an
// optional fraction and exponent, or .inf/.nan (refused later as not finite). No 0x.., 0o.., 1_000.
bool plain_number(const YAML::Node& n, bool integer) {
  if (!n.IsScalar() || n.Tag() != "?") return false;
  const std::string& t = n.Scalar();
  std::size_t i = (!t.empty() && (t[0] == '-' || t[0] == '+')) ? 1 : 0;
  if (!integer) {
    const std::string rest = t.substr(i);
    for (const char* special : {".inf", ".Inf", ".INF", ".nan", ".NaN", ".NAN"})
      if (rest == special) return true;
  }
  const auto digits = [&t, &i] {
    const std::size_t from = i;
    while (i < t.size() && t[i] >= '0' && t[i] <= '9') ++i;
    return i - from;
  };
  std::size_t count = digits();
  if (integer) return count > 0 && i == t.size();
  if (i < t.size() && t[i] == '.') {
    ++i;
    count += digits();
  }
  if (count == 0) return false;
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    if (i < t.size() && (t[i] == '-' || t[i] == '+')) ++i;
    if (digits() == 0) return false;
  }
  return i == t.size();
}

// Levels a document may have with every alias expanded: the parser stops at 500 as written; an
// alias inside its own anchor (`a: &x [*x]`) would have no end.
constexpr int kMaxExpandedDepth = 1000;

// yaml-cpp keeps the first of two equal keys and silently drops the second; we reject it. Counts
// every node visited (an alias at each use) against kMaxYamlNodes, and the depth reached.
void reject_duplicate_keys(const YAML::Node& n, const std::string& file, const std::string& path,
                           std::size_t& visited, int depth) {
  if (++visited > kMaxYamlNodes)
    throw ScenarioError(file, line_of(n), col_of(n), path.empty() ? "<root>" : path,
                        "more than " + std::to_string(kMaxYamlNodes) +
                            " YAML nodes with every alias expanded: not a scenario");
  if (depth > kMaxExpandedDepth)
    throw ScenarioError(file, line_of(n), col_of(n), path.empty() ? "<root>" : path,
                        "nested deeper than " + std::to_string(kMaxExpandedDepth) +
                            " levels with every alias expanded (an alias inside its own anchor?)");
  if (n.IsMap()) {
    std::map<std::string, int> first_line;
    for (const auto& kv : n) {
      const std::string k = kv.first.Scalar();
      const std::string kp = path.empty() ? k : path + "." + k;
      const auto [it, fresh] = first_line.emplace(k, line_of(kv.first));
      if (!fresh)
        throw ScenarioError(file, line_of(kv.first), col_of(kv.first), kp,
                            "duplicate key (first at line " + std::to_string(it->second) + ")");
      reject_duplicate_keys(kv.second, file, kp, visited, depth + 1);
    }
  } else if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i)
      reject_duplicate_keys(n[i], file, path + "[" + std::to_string(i) + "]", visited, depth + 1);
  }
}

}  // namespace

YAML::Node parse_yaml_document(const std::string& text, const std::string& file, const std::string& at) {
  YAML::Node doc;
  try {
    doc = YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {  // its own message is "bad file"
    const int line = e.mark.line >= 0 ? e.mark.line + 1 : 0;
    throw ScenarioError(file, line, e.mark.column >= 0 ? e.mark.column + 1 : 0, at,
                        "YAML nested too deep (limit " + std::to_string(e.depth()) + " levels) at line " +
                            std::to_string(line));
  } catch (const YAML::Exception& e) {
    throw ScenarioError(file, e.mark.line >= 0 ? e.mark.line + 1 : 0, e.mark.column >= 0 ? e.mark.column + 1 : 0, at,
                        "YAML syntax error: " + e.msg);
  }
  std::size_t visited = 0;
  reject_duplicate_keys(doc, file, at, visited, 0);
  return doc;
}

ScenarioError::ScenarioError(std::string f, int l, int col, std::string k, const std::string& reason)
    : std::runtime_error(format(f, l, col, k, reason)), file(std::move(f)), line(l), key(std::move(k)) {}

YamlMap::YamlMap(const YAML::Node& node, std::string file, std::string path)
    : node_(node), file_(std::move(file)), path_(std::move(path)) {
  if (!node_.IsMap()) {
    throw ScenarioError(file_, line_of(node_), col_of(node_), path_.empty() ? "<root>" : path_,
                        "expected a map");
  }
}

bool YamlMap::has(const std::string& key) const { return bool(node_[key]); }

std::string YamlMap::key_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void YamlMap::fail(const std::string& key, const std::string& reason) const {
  const YAML::Node n = node_[key];
  fail_at(n ? n : node_, key, reason);
}

void YamlMap::fail_at(const YAML::Node& n, const std::string& key, const std::string& reason) const {
  throw ScenarioError(file_, line_of(n), col_of(n), key_path(key), reason);
}

YAML::Node YamlMap::get(const std::string& key) const {
  used_.insert(key);
  return node_[key];
}

double YamlMap::number(const std::string& key, std::optional<double> def, double lo, double hi) {
  const YAML::Node n = get(key);
  if (!n) {
    if (def) return *def;
    fail(key, "missing required number");
  }
  if (!n.IsScalar()) fail_at(n, key, "expected a number");
  if (!plain_number(n, false)) fail_at(n, key, "expected a number (plain decimal, no quotes or tag), got " + written(n));
  double v = 0.0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    fail_at(n, key, "expected a number, got " + written(n));
  }
  if (!std::isfinite(v)) fail_at(n, key, "must be finite, got '" + n.Scalar() + "'");
  if (v < lo || v > hi) {
    std::ostringstream os;
    os << "must be in [" << lo << ", " << hi << "], got " << v;
    fail_at(n, key, os.str());
  }
  return v;
}

std::int64_t YamlMap::integer(const std::string& key, std::optional<std::int64_t> def,
                              std::int64_t lo, std::int64_t hi) {
  const YAML::Node n = get(key);
  if (!n) {
    if (def) return *def;
    fail(key, "missing required integer");
  }
  std::int64_t v = 0;
  try {
    if (!plain_number(n, true)) throw YAML::Exception(n.Mark(), "");
    v = n.as<std::int64_t>();
  } catch (const YAML::Exception&) {
    fail_at(n, key, n.IsScalar() ? "expected an integer (plain decimal digits), got " + written(n) : "expected an integer");
  }
  if (v < lo || v > hi) {
    std::ostringstream os;
    os << "must be in [" << lo << ", " << hi << "], got " << v;
    fail_at(n, key, os.str());
  }
  return v;
}

std::string YamlMap::string(const std::string& key, std::optional<std::string> def) {
  const YAML::Node n = get(key);
  if (!n) {
    if (def) return *def;
    fail(key, "missing required string");
  }
  if (!n.IsScalar()) fail_at(n, key, "expected a string");
  return n.Scalar();
}

std::string YamlMap::choice(const std::string& key, const std::vector<std::string>& allowed,
                            std::optional<std::string> def) {
  const std::string v = string(key, def);
  for (const auto& a : allowed)
    if (a == v) return v;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  fail(key, "'" + v + "' is not one of: " + list);
}

bool YamlMap::boolean(const std::string& key, std::optional<bool> def) {
  const YAML::Node n = get(key);
  if (!n) {
    if (def) return *def;
    fail(key, "missing required boolean");
  }
  if (n.IsScalar() && n.Tag() == "?" && (n.Scalar() == "true" || n.Scalar() == "false")) return n.Scalar() == "true";
  fail_at(n, key, n.IsScalar() ? "expected true or false, got " + written(n) : "expected true or false");
}

std::vector<double> YamlMap::numbers(const std::string& key, std::size_t count) {
  const YAML::Node n = get(key);
  if (!n) fail(key, "missing required list of " + std::to_string(count) + " numbers");
  if (!n.IsSequence() || n.size() != count)
    fail_at(n, key, "expected a list of " + std::to_string(count) + " numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < count; ++i) {
    double v = 0.0;
    try {
      if (!plain_number(n[i], false)) throw YAML::Exception(n[i].Mark(), "");
      v = n[i].as<double>();
    } catch (const YAML::Exception&) {
      fail_at(n[i], key + "[" + std::to_string(i) + "]",
              n[i].IsScalar() ? "expected a number (plain decimal, no quotes or tag), got " + written(n[i])
                              : "expected a number");
    }
    if (!std::isfinite(v)) fail_at(n[i], key + "[" + std::to_string(i) + "]", "must be finite");
    out.push_back(v);
  }
  return out;
}

Vec3 YamlMap::vec3(const std::string& key, std::optional<Vec3> def) {
  if (!has(key)) {
    used_.insert(key);
    if (def) return *def;
    fail(key, "missing required [x, y, z]");
  }
  const auto v = numbers(key, 3);
  return Vec3(v[0], v[1], v[2]);
}

YAML::Node YamlMap::node(const std::string& key) { return get(key); }

YamlMap YamlMap::map(const std::string& key) {
  const YAML::Node n = get(key);
  if (!n) fail(key, "missing required section");
  if (!n.IsMap()) fail_at(n, key, "expected a map");
  return YamlMap(n, file_, key_path(key));
}

void YamlMap::finish() const {
  for (const auto& kv : node_) {
    const std::string k = kv.first.Scalar();
    if (!used_.count(k)) fail_at(kv.first, k, "unknown key");
  }
}

}  // namespace swarmsim
