#pragma once
// Three broken runs for the tests of every consumer of the verdict (docs/RESULTS.md, the verdict):
// real runs, not hand-written metrics.
//   non_finite: two quadcopters of mass 1e-9 kg in gusts of sigma 1e300 N: the acceleration overflows
//               in the first tick, every state is NaN from then on (inproc, 2 s; status unphysical).
//   flipped:    the hexagon swap whose lost samples read as zero (scenarios/stress/, inproc, 2 s):
//               drones flip (status unphysical).
//   agent_lost: a dds lockstep run of scenarios/faults/trio-hover.yaml (30 s) with agent 2 killed
//               (SIGKILL) mid-run, as recorded by tests/data/broken_runs/make_agent_lost.sh: its
//               metrics.json, scenario.yaml and trajectories.csv (status incomplete, agent 2 lost).
// write_broken_run() makes a results directory of any of them (as `swarm run` would).
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "swarmsim/scenario/load.hpp"
#include "swarmsim/sim/inproc.hpp"
#include "swarmsim/sim/results.hpp"

namespace swarmsim::test {

enum class Broken { non_finite, flipped, agent_lost };
inline const char* to_string(Broken b) {
  return b == Broken::non_finite ? "non-finite" : b == Broken::flipped ? "flipped" : "agent-lost";
}

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  if (!f) throw std::runtime_error("cannot read " + p.string());
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

inline std::filesystem::path agent_lost_dir() {
  return std::filesystem::path(SWARMSIM_SOURCE_DIR) / "tests/data/broken_runs/agent-lost";
}

inline Scenario non_finite_scenario() {
  return load_scenario_string(R"(name: broken-non-finite
duration: 2
defaults:
  body: {mass: 1e-9}
drones:
  - {id: 1, reference: [0, 0, -1], start: {position: [0, 0, 0]}}
  - {id: 2, reference: [1, 0, -1], start: {position: [1, 0, 0]}}
gusts: {force_sigma: 1e300, correlation_time: 0.1}
)",
                              "broken-non-finite");
}

inline Scenario flipped_scenario() {
  Scenario s = load_scenario_file(SWARMSIM_SOURCE_DIR "/scenarios/stress/hexagon-swap-stale-zero.yaml");
  s.name = "broken-flipped";
  s.duration_s = 2.0;
  return s;
}

inline Scenario broken_scenario(Broken b) {
  if (b == Broken::non_finite) return non_finite_scenario();
  if (b == Broken::flipped) return flipped_scenario();
  return load_scenario_file((agent_lost_dir() / "scenario.yaml").string());
}

// The run's metrics.json (with its verdict): run now (inproc), or as recorded (agent_lost).
inline nlohmann::json broken_metrics(Broken b) {
  if (b == Broken::agent_lost) return nlohmann::json::parse(read_text(agent_lost_dir() / "metrics.json"));
  return sim::run_inproc(broken_scenario(b)).metrics;
}

// A results directory at `dir` (which must not exist): scenario.yaml, metrics.json, links.json,
// trajectories.csv.
inline void write_broken_run(Broken b, const std::filesystem::path& dir) {
  if (b == Broken::agent_lost) {
    std::filesystem::create_directories(dir);
    for (const char* f : {"scenario.yaml", "metrics.json", "links.json", "trajectories.csv"})
      std::filesystem::copy_file(agent_lost_dir() / f, dir / f);
    return;
  }
  const Scenario s = broken_scenario(b);
  sim::ResultsDir rd(dir);
  sim::TrajectorySink traj(rd.staged("trajectories.csv"));
  sim::InprocOptions o;
  o.trajectories = &traj;
  sim::RunOutput out = sim::run_inproc(s, o);
  out.metrics["results_dir"] = dir.string();
  sim::write_results(rd, s, out, &traj);
}

}  // namespace swarmsim::test
