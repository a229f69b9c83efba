#include "swarmsim/sweep/set_args.hpp"

#include <charconv>
#include <cmath>
#include <set>

#include "swarmsim/scenario/load.hpp"
#include "swarmsim/scenario/overrides.hpp"
#include "swarmsim/sweep/grid.hpp"
#include "swarmsim/sweep/keys.hpp"

namespace swarmsim::sweep {

namespace {

// "FILE:LINE:COL: KEY: REASON" -> "KEY: REASON" (the value came from the command line, not the file).
std::string without_file(const ScenarioError& e) {
  std::string w = e.what();
  const std::string key = ": " + (e.key.empty() ? std::string("<root>") : e.key) + ": ";
  const auto at = w.find(key);
  return at == std::string::npos ? w : w.substr(at + 2);
}

double number_of(const SetArg& a) {
  double v = 0.0;
  const auto r = std::from_chars(a.value.data(), a.value.data() + a.value.size(), v);
  if (a.value.empty() || r.ec != std::errc() || r.ptr != a.value.data() + a.value.size() || !std::isfinite(v))
    throw SweepError("--set " + a.text(),
                     "'" + printable(a.value, 200) + "' is not a finite number (" + a.key + " is a sweep key)");
  return v;
}

}  // namespace

std::string SetArg::text() const { return printable(key, 200) + "=" + printable(value, 200); }

SetArg parse_set(std::string_view arg) {
  const auto eq = arg.find('=');
  if (eq == std::string_view::npos || eq == 0)
    throw SweepError("--set", "expected KEY=VALUE (e.g. duration=5, seed=7, links.default=thesis-udp), got '" +
                                  printable(std::string(arg), 200) + "'");
  return SetArg{std::string(arg.substr(0, eq)), std::string(arg.substr(eq + 1))};
}

namespace {

// One set alone on the file: throws SweepError naming it if it is bad by itself.
void try_alone(const std::string& file, const Scenario& base, const SetArg& a) {
  try {
    if (is_sweep_key(a.key)) {
      Scenario s = base;
      apply_key(s, a.key, number_of(a));
      validate_run(s);
    } else {
      load_scenario_file(file, {PathOverride{a.key, a.value}});
    }
  } catch (const SweepError& e) {
    if (e.key.rfind("--set", 0) == 0) throw;
    throw SweepError("--set " + a.text(), printable(e.what(), 600));
  } catch (const ScenarioError& e) {
    throw SweepError("--set " + a.text(), without_file(e));
  } catch (const std::invalid_argument& e) {
    throw SweepError("--set " + a.text(), printable(e.what(), 600));
  }
}

}  // namespace

Scenario load_with_sets(const std::string& file, const std::vector<std::string>& sets) {
  const Scenario base = load_scenario_file(file);  // the file's own errors first, with its lines
  std::vector<SetArg> args;
  std::vector<PathOverride> paths;
  std::vector<std::pair<std::string, double>> keys;
  std::set<std::string> seen;
  std::string all;
  for (const std::string& text : sets) {
    const SetArg& a = args.emplace_back(parse_set(text));
    if (!seen.insert(a.key).second) throw SweepError("--set " + a.text(), printable(a.key, 200) + " given twice");
    all += (all.empty() ? "" : " ") + a.text();
    if (is_sweep_key(a.key))
      keys.emplace_back(a.key, number_of(a));
    else
      paths.push_back({a.key, a.value});
  }
  if (sets.empty()) return base;
  // Together first (a drone made flying needs its start set beside it); if that fails, each alone
  // names the one that is bad by itself, else the error is the combination's.
  std::string why;
  try {
    Scenario s = paths.empty() ? base : load_scenario_file(file, paths);
    apply_keys(s, keys);
    validate_run(s);
    return s;
  } catch (const ScenarioError& e) {
    why = without_file(e);
  } catch (const std::exception& e) {
    why = printable(e.what(), 600);
  }
  for (const SetArg& a : args) try_alone(file, base, a);
  throw SweepError("--set " + all, "invalid together: " + why);
}

}  // namespace swarmsim::sweep
