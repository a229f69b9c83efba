#include "swarmsim/sweep/sweep.hpp"

#include <algorithm>
#include <cmath>

#include "swarmsim/sweep/stats.hpp"

namespace swarmsim::sweep {

namespace {

std::string cell(double v) { return std::isfinite(v) ? number_text(v) : std::string(); }

// RFC 4180 quoting; a newline inside a message becomes a space (one row per run).
std::string quoted(std::string s) {
  std::replace(s.begin(), s.end(), '\n', ' ');
  std::replace(s.begin(), s.end(), '\r', ' ');
  if (s.find_first_of(",\"") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string key_cells(const SweepPlan& plan, const std::vector<double>& values) {
  std::string t;
  for (std::size_t i = 0; i < plan.axes.size(); ++i) t += number_text(values[i]) + ",";
  return t;
}

}  // namespace

bool run_sweep(const SweepPlan& plan, const RunOne& run, const PoolOptions& opt, const OnDone& on_done) {
  std::vector<Scenario> scenarios;
  scenarios.reserve(plan.runs.size());
  for (const RunSpec& r : plan.runs) scenarios.push_back(r.scenario);
  return run_forked(scenarios, run, opt, on_done);
}

void run_sequential(const SweepPlan& plan, const RunOne& run, const OnDone& on_done) {
  for (std::size_t i = 0; i < plan.runs.size(); ++i) on_done(i, run_here(plan.runs[i].scenario, run));
}

std::string csv_header(const SweepPlan& plan) {
  std::string h;
  for (const Axis& a : plan.axes) h += a.key + ",";
  h += "seed,status,whole,ticks_recorded,min_distance,min_distance_t,collided,collisions,left_physics,"
       "beyond_actuator_limits,controller_degraded,under_resolved,safe";
  for (DroneId id : plan.flying_ids)
    for (const char* ax : {"x", "y", "z"}) h += ",rms_modified_" + std::to_string(id) + "_" + ax;
  return h + ",max_tilt_deg,wall_time_s,error\n";
}

std::string csv_row(const SweepPlan& plan, std::size_t run, const RunResult& r) {
  const RunSpec& spec = plan.runs.at(run);
  std::vector<std::string> c;
  for (double v : spec.values) c.push_back(number_text(v));
  c.push_back(std::to_string(spec.seed));
  const sim::RunVerdict& v = r.verdict;
  auto flag = [&](bool b) { return r.ok ? std::string(b ? "1" : "0") : std::string(); };
  auto count = [&](std::int64_t n) { return r.ok ? std::to_string(n) : std::string(); };
  c.push_back(r.ok ? v.status : "failed");  // the verdict's status; failed also when the runner failed
  c.push_back(flag(v.whole));
  c.push_back(count(v.ticks_recorded));
  c.push_back(r.ok ? cell(r.min_distance) : "");
  c.push_back(r.ok ? cell(r.min_distance_t) : "");
  c.push_back(flag(r.collided()));
  c.push_back(count(v.collisions));
  c.push_back(count(v.left_physics));
  c.push_back(count(v.beyond_actuator_limits));
  c.push_back(count(v.controller_degraded));
  c.push_back(flag(v.under_resolved));
  c.push_back(flag(r.safe()));
  for (DroneId id : plan.flying_ids) {
    const auto it = std::find_if(r.rms_modified.begin(), r.rms_modified.end(), [id](const DroneRms& d) { return d.id == id; });
    const bool has = r.ok && it != r.rms_modified.end();
    c.push_back(has ? cell(it->x) : "");
    c.push_back(has ? cell(it->y) : "");
    c.push_back(has ? cell(it->z) : "");
  }
  c.push_back(r.ok ? cell(r.max_tilt_deg) : "");
  c.push_back(cell(r.wall_time_s));
  c.push_back(quoted(r.ok || !r.error.empty() ? r.error : "failed"));
  std::string row;
  for (std::size_t i = 0; i < c.size(); ++i) row += (i ? "," : "") + c[i];
  return row + "\n";
}

std::string summary_csv(const SweepPlan& plan, const Results& results) {
  std::string out;
  for (const Axis& a : plan.axes) out += a.key + ",";
  out += "runs,failed,collided,p_collision,p_collision_lo95,p_collision_hi95,"
         "min_distance_min,min_distance_median,min_distance_max,unphysical,beyond_actuator_limits,incomplete,safe\n";
  const auto grid = expand_grid(plan.axes);
  std::vector<std::vector<std::size_t>> runs_of(grid.size());  // finished runs per point: one pass, O(runs)
  for (std::size_t i = 0; i < plan.runs.size(); ++i)
    if (results.at(i)) runs_of.at(plan.runs[i].point).push_back(i);
  for (std::size_t p = 0; p < grid.size(); ++p) {
    if (runs_of[p].empty()) continue;  // never ran (a stopped sweep): no row
    std::int64_t runs = 0, failed = 0, collided = 0, unphysical = 0, beyond = 0, incomplete = 0, safe = 0;
    std::vector<double> dmin;
    for (std::size_t i : runs_of[p]) {
      const RunResult& r = *results[i];
      ++runs;
      if (!r.ok) {
        ++failed;
        continue;
      }
      if (r.collided()) ++collided;
      if (r.verdict.left_physics > 0) ++unphysical;
      if (r.verdict.beyond_actuator_limits > 0) ++beyond;
      if (!r.verdict.whole) ++incomplete;
      if (r.safe()) ++safe;
      if (std::isfinite(r.min_distance)) dmin.push_back(r.min_distance);
    }
    out += key_cells(plan, grid[p]) + std::to_string(runs) + "," + std::to_string(failed) + ",";
    const std::int64_t n = runs - failed;
    if (n > 0) {
      const Interval w = wilson_interval(collided, n);
      out += std::to_string(collided) + "," + cell(double(collided) / double(n)) + "," + cell(w.lo) + "," + cell(w.hi);
    } else {
      out += ",,,";
    }
    if (!dmin.empty())
      out += "," + cell(*std::min_element(dmin.begin(), dmin.end())) + "," + cell(median(dmin)) + "," +
             cell(*std::max_element(dmin.begin(), dmin.end()));
    else
      out += ",,,";
    for (const std::int64_t k : {unphysical, beyond, incomplete, safe})
      out += "," + (runs > failed ? std::to_string(k) : std::string());
    out += "\n";
  }
  return out;
}

}  // namespace swarmsim::sweep
