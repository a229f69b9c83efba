// The plant's "stopped recording" exit (docs/DDS.md section 4: "Plant, no acknowledgement from the
// collector for tick-timeout (the flow control of section 2): Status `failed` 'the orchestrator stopped
// recording at tick K', exit 5"; plant/src/plant_node.cpp). Provoked by SIGSTOPping the orchestrator of
// a lockstep run: no Clock comes, the plant ends after tick-timeout (10 s: the collector's 2 x tick-timeout
// is 20 s, docs/DDS.md) with exit 5. After SIGCONT the orchestrator finds its plant dead; docs/FAULTS.md
// (lost plant) and docs/RESULTS.md ("a dds run whose plant died ... every tick recorded until then is
// written whole, with verdict status failed", exit 1) say what it must do then. Domains 215..216.
#include <catch2/catch.hpp>

#include <algorithm>

#include <nlohmann/json.hpp>

#include "dds_test_support.hpp"

using namespace swarmsim::dds::test;

namespace {

// The state letter of /proc/PID/stat ('Z': ended, not reaped; '?' if gone).
char proc_state(pid_t pid) {
  const std::string s = read_file("/proc/" + std::to_string(pid) + "/stat");
  const auto close = s.rfind(')');
  return close == std::string::npos || close + 2 >= s.size() ? '?' : s[close + 2];
}

struct Stopped {
  int rc = -1;
  pid_t plant = -1;
  char plant_state = '?';  // before SIGCONT
  double ended_after = -1;  // [s] from SIGSTOP of the orchestrator to the plant's end
  std::string err;
  fs::path out_dir;
};

// A lockstep trio-hover run whose orchestrator is SIGSTOPped 0.3 s into the run, until its plant ended.
Stopped run_stopped(const TempDir& dir, int domain) {
  const fs::path file = fs::path(SWARMSIM_SOURCE_DIR) / "scenarios/faults/trio-hover.yaml";  // 30 s of sim
  SwarmRun r = start_swarm(dir, "run", file, dds_args("cyclone", domain), dir / "tmp");
  REQUIRE(wait_for_text(r.stderr_file, "processes ready after", *r.process, 30s));
  Stopped o;
  o.out_dir = r.out_dir;
  for (pid_t c : children_of(r.process->pid()))
    if (cmdline_of(c).find("swarm-plant") != std::string::npos) o.plant = c;
  REQUIRE(o.plant > 0);
  std::this_thread::sleep_for(300ms);  // well into the run (30 s of sim take several seconds in lockstep)
  REQUIRE(r.process->running());
  r.process->signal(SIGSTOP);
  const auto stopped = Clock::now();
  // The stopped orchestrator cannot reap: the plant's end shows as a zombie.
  while ((o.plant_state = proc_state(o.plant)) != 'Z' && o.plant_state != '?' && Clock::now() - stopped < 30s)
    std::this_thread::sleep_for(20ms);
  o.ended_after = std::chrono::duration<double>(Clock::now() - stopped).count();
  r.process->signal(SIGCONT);
  o.rc = r.process->finish(60s);
  o.err = read_file(r.stderr_file);
  return o;
}

}  // namespace

TEST_CASE("lockstep: an orchestrator that stops recording ends the plant with exit 5 after tick-timeout",
          "[dds][process][faults]") {
  TempDir dir("stopped-recording");
  const Stopped o = run_stopped(dir, 215);
  INFO("plant ended " << o.ended_after << " s after the orchestrator stopped\n" << o.err);
  CHECK(o.plant_state == 'Z');
  CHECK(o.ended_after >= 10.0 - 0.1);  // not before tick-timeout
  CHECK(o.ended_after <= 10.0 + 2.0);  // nor long after (polling, scheduling)
  // The launcher names the plant and its exit code 5 (a peer lost).
  CHECK(o.err.find("swarm-plant (pid " + std::to_string(o.plant) + ") exited with code 5") != std::string::npos);
  CHECK(o.rc == 1);  // the plant died mid-run: failed
}

// What was recorded before the plant stopped is written whole, marked failed (docs/RESULTS.md). The
// collector ends by its own "no progress" timeout (2 x tick-timeout) after the SIGCONT: the plant's exit 5
// reads as a whole run with agents lost to the launcher, and its failed Status, written while the
// orchestrator was stopped, does not reach the collector.
TEST_CASE("lockstep: after the plant stopped for want of Clock, the orchestrator writes what it recorded",
          "[dds][process][faults]") {
  TempDir dir("stopped-recording-results");
  const Stopped o = run_stopped(dir, 216);
  INFO(o.err);
  CHECK(o.rc == 1);
  REQUIRE(fs::exists(o.out_dir / "metrics.json"));
  REQUIRE(fs::exists(o.out_dir / "trajectories.csv"));
  const auto m = nlohmann::json::parse(read_file(o.out_dir / "metrics.json"));
  CHECK(m.at("verdict").at("status") == "failed");
  CHECK(m.at("failure").get<std::string>().find("no progress at tick") != std::string::npos);
  const long recorded = m.at("ticks_recorded").get<long>();
  CHECK(recorded > 0);
  CHECK(recorded < 6000);  // 30 s at 200 Hz: the run was cut
  const std::string csv = read_file(o.out_dir / "trajectories.csv");
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 1 + 3 * recorded);  // header + every recorded tick, 3 drones
  bool plant_exit_5 = false;
  for (const auto& p : m.at("processes"))
    if (p.at("process") == "swarm-plant") plant_exit_5 = p.at("exit").get<std::string>().find("code 5") != std::string::npos;
  CHECK(plant_exit_5);
}
