#pragma once
// A seeded mutator of scenario files for the fuzz test: token-level edits (numbers to NaN, inf,
// -1, 1e308, huge integers, strings), line edits (delete, duplicate, swap, re-indent), structural
// edits (unknown keys, wrong types, deep nesting, alias bombs, long strings), truncation, binary
// garbage and empty files. Same seed, same base -> same bytes (pcg32.hpp).
#include <algorithm>
#include <cctype>
#include <cstdint>
#include <string>
#include <vector>

#include "pcg32.hpp"

namespace swarmsim::faults {

namespace detail {

inline std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> out;
  std::string::size_type at = 0;
  while (at < text.size()) {
    const auto nl = text.find('\n', at);
    out.push_back(text.substr(at, nl == std::string::npos ? std::string::npos : nl - at));
    if (nl == std::string::npos) break;
    at = nl + 1;
  }
  return out;
}

inline std::string join_lines(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

inline std::string indent_of(const std::string& line) { return line.substr(0, line.find_first_not_of(' ')); }

// The key of a "  key: value" line ("" if none; a list item's "- key:" gives key).
inline std::string key_of(const std::string& line) {
  auto b = line.find_first_not_of(" -");
  const auto colon = line.find(':');
  if (b == std::string::npos || colon == std::string::npos || colon < b) return "";
  return line.substr(b, colon - b);
}

// Offsets [begin, end) of every number-like token (digits, sign, dot, exponent) outside comments.
inline std::vector<std::pair<std::size_t, std::size_t>> number_tokens(const std::string& line) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  const std::size_t end = std::min(line.find('#'), line.size());
  for (std::size_t i = 0; i < end;) {
    const bool starts = std::isdigit(static_cast<unsigned char>(line[i])) ||
                        ((line[i] == '-' || line[i] == '.') && i + 1 < end &&
                         std::isdigit(static_cast<unsigned char>(line[i + 1])));
    if (!starts || (i > 0 && (std::isalnum(static_cast<unsigned char>(line[i - 1])) || line[i - 1] == '_'))) {
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    while (j < end && (std::isdigit(static_cast<unsigned char>(line[j])) || line[j] == '.' || line[j] == 'e' ||
                       line[j] == 'E' || ((line[j] == '-' || line[j] == '+') && (line[j - 1] == 'e' || line[j - 1] == 'E'))))
      ++j;
    out.emplace_back(i, j);
    i = j;
  }
  return out;
}

}  // namespace detail

// The number replacements. On the lines that set the run's length (duration, control_rate,
// plant_rate) only values that must be rejected or keep the run short are used, so that every
// accepted case runs in well under a second.
inline const std::vector<std::string>& hostile_numbers() {
  static const std::vector<std::string> v{
      ".nan", "nan", "NaN", ".inf", "-.inf", "inf", "-1", "0", "-0", "1e308", "-1e308", "1e309", "4.9e-324",
      "9223372036854775807", "9223372036854775808", "-9223372036854775809", "18446744073709551616",
      "123456789012345678901234567890", "0x1F", "0o17", "1_000", "1.5.3", "1e", "--1", "+.5", "'3'", "\"3\"",
      "three", "~", "null", "true", "[]", "{}", "[1, 2]", "{a: 1}", "2147483648", "-2147483649", "1e-300"};
  return v;
}
inline bool sets_run_length(const std::string& key) {
  return key == "duration" || key == "control_rate" || key == "plant_rate";
}
inline bool short_run_safe(const std::string& value) {
  // A positive finite number larger than a few units could make a valid but long run.
  return !(value == "123456789012345678901234567890" || value == "2147483648" || value == "0x1F" || value == "0o17" ||
           value == "1_000");
}

// One mutation of `text` (a label of what was done is appended to `what`).
inline std::string mutate_once(const std::string& text, Pcg32& rng, std::string& what) {
  using namespace detail;
  std::vector<std::string> lines = split_lines(text);
  if (lines.empty()) lines.push_back("");
  const auto any_line = [&] { return rng.below(static_cast<std::uint32_t>(lines.size())); };
  const auto value_line = [&]() -> std::uint32_t {  // a "key: value" line, else any
    for (int tries = 0; tries < 50; ++tries) {
      const auto i = any_line();
      if (!key_of(lines[i]).empty() && lines[i].find(':') + 1 < lines[i].size()) return i;
    }
    return any_line();
  };
  const auto set_value = [&](std::uint32_t i, const std::string& v) {
    const auto colon = lines[i].find(':');
    if (colon == std::string::npos) lines[i] += ": " + v;
    else lines[i] = lines[i].substr(0, colon + 1) + " " + v;
  };
  switch (rng.below(20)) {
    case 0: {
      const auto i = any_line();
      what += "delete line " + std::to_string(i + 1) + "; ";
      lines.erase(lines.begin() + i);
      break;
    }
    case 1: {
      const auto i = any_line();
      what += "duplicate line " + std::to_string(i + 1) + "; ";
      lines.insert(lines.begin() + i, lines[i]);
      break;
    }
    case 2: {
      const auto i = any_line(), j = any_line();
      what += "swap lines " + std::to_string(i + 1) + "," + std::to_string(j + 1) + "; ";
      std::swap(lines[i], lines[j]);
      break;
    }
    case 3:
    case 4:
    case 5: {  // a number -> a hostile value
      for (int tries = 0; tries < 50; ++tries) {
        const auto i = any_line();
        const auto toks = number_tokens(lines[i]);
        if (toks.empty()) continue;
        const auto [b, e] = toks[rng.below(static_cast<std::uint32_t>(toks.size()))];
        std::string v = rng.pick(hostile_numbers());
        if (sets_run_length(key_of(lines[i])))
          while (!short_run_safe(v)) v = rng.pick(hostile_numbers());
        what += "line " + std::to_string(i + 1) + " number -> " + v + "; ";
        lines[i] = lines[i].substr(0, b) + v + lines[i].substr(e);
        break;
      }
      break;
    }
    case 6: {  // a number scaled (mostly still valid: exercises `swarm run`)
      for (int tries = 0; tries < 50; ++tries) {
        const auto i = any_line();
        const auto toks = number_tokens(lines[i]);
        if (toks.empty()) continue;
        const auto [b, e] = toks[rng.below(static_cast<std::uint32_t>(toks.size()))];
        const std::string v = lines[i].substr(b, e - b);
        const std::string scaled = std::vector<std::string>{"0.5*", "2*", "1.1*", "-1*"}[rng.below(4)];
        std::string nv;
        try {
          const double factor = std::stod(scaled);
          nv = std::to_string(std::stod(v) * factor);
        } catch (const std::exception&) {
          nv = v + "0";
        }
        what += "line " + std::to_string(i + 1) + " " + v + " -> " + nv + "; ";
        lines[i] = lines[i].substr(0, b) + nv + lines[i].substr(e);
        break;
      }
      break;
    }
    case 7: {  // re-indent a line
      const auto i = any_line();
      const std::string how = std::vector<std::string>{"+1", "+2", "-1", "-2", "tab"}[rng.below(5)];
      what += "indent line " + std::to_string(i + 1) + " " + how + "; ";
      if (how == "+1") lines[i] = " " + lines[i];
      if (how == "+2") lines[i] = "  " + lines[i];
      if (how == "-1" && !lines[i].empty() && lines[i][0] == ' ') lines[i].erase(0, 1);
      if (how == "-2") lines[i].erase(0, std::min<std::size_t>(2, indent_of(lines[i]).size()));
      if (how == "tab") lines[i] = "\t" + lines[i];
      break;
    }
    case 8: {  // an unknown key at some level
      const auto i = value_line();
      const std::string key = std::vector<std::string>{"colour", "kpp", "Duration", "drone", "links2", "<<", "\"\"",
                                                       "? [a, b]", "id ", "k_avoid"}[rng.below(10)];
      what += "unknown key '" + key + "' after line " + std::to_string(i + 1) + "; ";
      std::string ind = indent_of(lines[i]);
      if (lines[i].find_first_not_of(' ') != std::string::npos && lines[i][ind.size()] == '-') ind += "  ";
      lines.insert(lines.begin() + i + 1, ind + key + ": 1");
      break;
    }
    case 9: {  // a value of the wrong type
      const auto i = value_line();
      std::string v = std::vector<std::string>{"[1, 2, 3]", "{a: 1}", "text", "\"\"", "[]", "{}", "~", "|\n  block",
                                                     "[1, [2, 3], 4]", "[.nan, 0, 0]", "!!binary aGVsbG8=", "true",
                                                     "&anchor 3", "*undefined_alias", "[1, 2", "\"two\\nlines\"",
                                                     "\"\\e[31mred\\e[0m\\0\"", "\"\\t\\r\\x7f\""}[rng.below(18)];
      if (sets_run_length(key_of(lines[i])) && v == "&anchor 3") v = "&anchor 0.03";
      what += "line " + std::to_string(i + 1) + " value -> " + v + "; ";
      set_value(i, v);
      break;
    }
    case 10: {  // truncate at a byte offset
      const std::string all = join_lines(lines);
      const auto at = rng.below(static_cast<std::uint32_t>(all.size() + 1));
      what += "truncate at byte " + std::to_string(at) + "; ";
      return all.substr(0, at);
    }
    case 11: {  // a few random bytes (any of 256) inserted
      std::string all = join_lines(lines);
      const int n = 1 + int(rng.below(8));
      for (int k = 0; k < n; ++k)
        all.insert(all.begin() + rng.below(static_cast<std::uint32_t>(all.size() + 1)), char(rng.below(256)));
      what += std::to_string(n) + " random bytes; ";
      return all;
    }
    case 12: {  // a YAML-special character replaces one character
      std::string all = join_lines(lines);
      if (all.empty()) return all;
      const std::string specials = ":{}[],&*#?|-<>=!%@`'\"\t\\";
      const auto at = rng.below(static_cast<std::uint32_t>(all.size()));
      all[at] = specials[rng.below(static_cast<std::uint32_t>(specials.size()))];
      what += "special char at byte " + std::to_string(at) + "; ";
      return all;
    }
    case 13: {  // deep nesting as a value
      const auto i = value_line();
      const int depth = std::vector<int>{10, 100, 1000, 5000, 50000}[rng.below(5)];
      const bool seq = rng.chance(50);
      std::string v = seq ? std::string(depth, '[') + "1" + std::string(depth, ']') : "";
      if (!seq) {
        for (int k = 0; k < depth; ++k) v += "{a: ";
        v += "1" + std::string(depth, '}');
      }
      what += "line " + std::to_string(i + 1) + " nested " + (seq ? "lists" : "maps") + " depth " + std::to_string(depth) + "; ";
      set_value(i, v);
      break;
    }
    case 14: {  // a very long string as a value or as a key
      const auto i = value_line();
      const std::size_t n = std::vector<std::size_t>{1000, 100000, 1000000}[rng.below(3)];
      const std::string s(n, char('a' + rng.below(26)));
      if (rng.chance(50)) {
        what += "line " + std::to_string(i + 1) + " value -> string of " + std::to_string(n) + "; ";
        set_value(i, s);
      } else {
        what += "key of " + std::to_string(n) + " chars after line " + std::to_string(i + 1) + "; ";
        lines.insert(lines.begin() + i + 1, indent_of(lines[i]) + s + ": 1");
      }
      break;
    }
    case 15: {  // an alias bomb ("billion laughs") under an unknown key
      what += "alias bomb; ";
      std::string bomb = "lol0: &l0 [x, x, x, x, x, x, x, x, x]\n";
      for (int k = 1; k < 12; ++k) {
        bomb += "lol" + std::to_string(k) + ": &l" + std::to_string(k) + " [";
        for (int r = 0; r < 9; ++r) bomb += std::string(r ? ", " : "") + "*l" + std::to_string(k - 1);
        bomb += "]\n";
      }
      return bomb + join_lines(lines);
    }
    case 16: {  // a block of lines moved elsewhere
      const auto i = any_line();
      const auto n = std::min<std::size_t>(1 + rng.below(6), lines.size() - i);
      std::vector<std::string> block(lines.begin() + i, lines.begin() + i + n);
      lines.erase(lines.begin() + i, lines.begin() + i + n);
      const auto to = rng.below(static_cast<std::uint32_t>(lines.size() + 1));
      lines.insert(lines.begin() + to, block.begin(), block.end());
      what += "move lines " + std::to_string(i + 1) + ".." + std::to_string(i + n) + " to " + std::to_string(to + 1) + "; ";
      break;
    }
    case 17: {  // a key renamed to another key of the file
      std::vector<std::uint32_t> keyed;
      for (std::uint32_t i = 0; i < lines.size(); ++i)
        if (!key_of(lines[i]).empty() && lines[i].find('#') != lines[i].find_first_not_of(' ')) keyed.push_back(i);
      if (keyed.size() < 2) break;
      const auto i = rng.pick(keyed), j = rng.pick(keyed);
      const std::string from = key_of(lines[i]), to = key_of(lines[j]);
      if (sets_run_length(to)) break;  // would give a copy of another value as the run's length
      const auto at = lines[i].find(from);
      lines[i] = lines[i].substr(0, at) + to + lines[i].substr(at + from.size());
      what += "line " + std::to_string(i + 1) + " key " + from + " -> " + to + "; ";
      break;
    }
    case 18: {  // a whole file of garbage, or empty
      const auto kind = rng.below(6);
      what += "whole file " + std::to_string(kind) + "; ";
      if (kind == 0) return "";
      if (kind == 1) return "   \n\n# only a comment\n";
      if (kind == 2) return "---\n...\n";
      if (kind == 3) return "- just\n- a list\n";
      if (kind == 4) return "plain scalar";
      std::string g(1 + rng.below(4096), '\0');
      for (char& c : g) c = char(rng.below(256));
      return g;
    }
    default: {  // a second YAML document, a tag or a directive
      const std::string v = std::vector<std::string>{"---\nname: second\n", "%YAML 1.2\n---\n", "%TAG ! tag:x,2000:\n---\n",
                                                     "!!map\n"}[rng.below(4)];
      what += "document marker; ";
      return rng.chance(50) ? v + join_lines(lines) : join_lines(lines) + v;
    }
  }
  return join_lines(lines);
}

// 1..3 mutations of `base`.
inline std::string mutate(const std::string& base, Pcg32& rng, std::string& what) {
  std::string text = base;
  const int n = 1 + int(rng.below(3));
  for (int k = 0; k < n; ++k) text = mutate_once(text, rng, what);
  return text;
}

}  // namespace swarmsim::faults
