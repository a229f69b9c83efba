#include "swarmsim/scenario/yaml_reader.hpp"

#include <cmath>
#include <sstream>

namespace swarmsim {

namespace {
// File text quoted in a message stays on one line and readable: control bytes as \n, \t, \xHH,
// and at most `max` bytes (a megabyte-long key or value is cut, with its length).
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
}  // namespace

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
  double v = 0.0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    fail_at(n, key, "expected a number, got '" + n.Scalar() + "'");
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
    if (!n.IsScalar()) throw YAML::Exception(n.Mark(), "");
    v = n.as<std::int64_t>();
  } catch (const YAML::Exception&) {
    fail_at(n, key, "expected an integer");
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
  try {
    return n.as<bool>();
  } catch (const YAML::Exception&) {
    fail_at(n, key, "expected true or false");
  }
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
      v = n[i].as<double>();
    } catch (const YAML::Exception&) {
      fail_at(n[i], key + "[" + std::to_string(i) + "]", "expected a number");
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
