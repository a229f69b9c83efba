#include "swarmsim/sweep/grid.hpp"

#include <charconv>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

#include "swarmsim/netem/link_config.hpp"
#include "swarmsim/scenario/load.hpp"
#include "swarmsim/sweep/keys.hpp"

namespace swarmsim::sweep {

SweepError::SweepError(std::string k, const std::string& reason)
    : std::runtime_error(k + ": " + reason), key(std::move(k)) {}

std::string number_text(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

Axis parse_axis(std::string_view arg) {
  const auto eq = arg.find('=');
  if (eq == std::string_view::npos || eq == 0)
    throw SweepError(std::string(arg), "expected KEY=v1,v2,... (e.g. delay=0,0.1,0.2)");
  Axis a;
  a.key = std::string(arg.substr(0, eq));
  std::string_view rest = arg.substr(eq + 1);
  if (rest.empty()) throw SweepError(a.key, "no values after '='");
  while (true) {
    const auto comma = rest.find(',');
    const std::string_view tok = rest.substr(0, comma);
    double v = 0.0;
    const auto r = std::from_chars(tok.data(), tok.data() + tok.size(), v);
    if (tok.empty() || r.ec != std::errc() || r.ptr != tok.data() + tok.size())
      throw SweepError(a.key, "'" + std::string(tok) + "' is not a number");
    if (!std::isfinite(v)) throw SweepError(a.key, "value must be finite, got '" + std::string(tok) + "'");
    a.values.push_back(v);
    if (comma == std::string_view::npos) break;
    rest = rest.substr(comma + 1);
  }
  return a;
}

std::vector<std::vector<double>> expand_grid(const std::vector<Axis>& axes) {
  std::vector<std::vector<double>> points{{}};
  for (const Axis& a : axes) {
    std::vector<std::vector<double>> next;
    next.reserve(points.size() * a.values.size());
    for (const auto& p : points)
      for (double v : a.values) {
        next.push_back(p);
        next.back().push_back(v);
      }
    points = std::move(next);
  }
  return points;
}

void validate_run(const Scenario& s) {
  validate_scenario(s);
  if (auto e = netem::check(s.links.default_link))
    throw std::invalid_argument("links.default." + e->key + ": " + e->reason);
  for (const auto& [pair, cfg] : s.links.overrides)
    if (auto e = netem::check(cfg))
      throw std::invalid_argument("links override " + std::to_string(pair.first) + " -> " +
                                  std::to_string(pair.second) + ": " + e->key + ": " + e->reason);
}

namespace {

std::string point_text(const std::vector<Axis>& axes, const std::vector<double>& values) {
  std::string t;
  for (std::size_t i = 0; i < axes.size(); ++i)
    t += (i ? " " : "") + axes[i].key + "=" + number_text(values[i]);
  return t;
}

}  // namespace

PlanRuns::PlanRuns(Scenario base, std::vector<Axis> axes, int seeds)
    : base_(std::move(base)), axes_(std::move(axes)), seeds_(std::size_t(seeds)), points_(1) {
  for (const Axis& a : axes_) points_ *= a.values.size();
}

std::vector<double> PlanRuns::values_of_point(std::size_t point) const {
  std::vector<double> v(axes_.size());
  for (std::size_t k = axes_.size(); k-- > 0;) {
    v[k] = axes_[k].values[point % axes_[k].values.size()];
    point /= axes_[k].values.size();
  }
  return v;
}

RunSpec PlanRuns::at(std::size_t i) const {
  if (i >= size()) throw std::out_of_range("sweep run " + std::to_string(i) + " of " + std::to_string(size()));
  RunSpec r;
  r.point = point_of(i);
  r.values = values_of_point(r.point);
  r.seed = base_.seed + std::uint64_t(i % seeds_);
  r.scenario = base_;
  std::vector<std::pair<std::string, double>> keys;
  for (std::size_t k = 0; k < axes_.size(); ++k) keys.emplace_back(axes_[k].key, r.values[k]);
  apply_keys(r.scenario, keys);
  r.scenario.seed = r.seed;
  return r;
}

SweepPlan make_plan(const Scenario& base, std::vector<Axis> axes, int seeds) {
  if (seeds < 1) throw SweepError("--seeds", "must be >= 1, got " + std::to_string(seeds));
  constexpr auto kMaxSeed = std::uint64_t(std::numeric_limits<std::int64_t>::max());
  if (base.seed > kMaxSeed - std::uint64_t(seeds - 1))
    throw SweepError("--seeds", "run seeds " + std::to_string(base.seed) + " + " + std::to_string(seeds - 1) +
                                    " exceed 2^63 - 1");
  std::set<std::string> seen;
  double runs = seeds;
  for (const Axis& a : axes) {
    if (!seen.insert(a.key).second) throw SweepError(a.key, "given twice");
    if (a.values.empty()) throw SweepError(a.key, "no values");
    runs *= double(a.values.size());
  }
  if (runs > double(kMaxRuns))
    throw SweepError(axes.empty() ? "--seeds" : "--grid/--seeds",
                     fmt::format("{:.0f}", runs) + " runs (grid points x seeds) are more than the " + std::to_string(kMaxRuns) +
                         " one sweep may hold: split it into several");
  // Each value alone first, so that an error names the one KEY=VALUE that causes it.
  for (const Axis& a : axes)
    for (double v : a.values) {
      Scenario s = base;
      apply_key(s, a.key, v);
      try {
        validate_run(s);
      } catch (const std::exception& e) {
        throw SweepError(a.key, "value " + number_text(v) + " is invalid: " + e.what());
      }
    }
  SweepPlan plan;
  for (const DroneSpec& d : base.drones)
    if (d.kind == DroneKind::flying) plan.flying_ids.push_back(d.id);
  plan.runs = PlanRuns(base, axes, seeds);
  plan.points = plan.runs.size() / std::size_t(seeds);
  for (std::size_t p = 0; p < plan.points; ++p) {  // every combination, one at a time
    const RunSpec r = plan.runs.at(p * std::size_t(seeds));
    try {
      validate_run(r.scenario);
    } catch (const std::exception& e) {
      throw SweepError(point_text(axes, r.values), std::string("invalid combination: ") + e.what());
    }
  }
  plan.axes = std::move(axes);
  return plan;
}

}  // namespace swarmsim::sweep
