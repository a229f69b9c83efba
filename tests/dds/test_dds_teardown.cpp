// Teardown of `swarm run --backend dds` mid-run: SIGINT / SIGTERM to the orchestrator, Ctrl-C to its
// process group, and kill -9 of the orchestrator (a dead agent or plant: test_dds_faults). Never a results directory (not even a hidden
// staging one), never a leftover scenario file, never a swarm-plant / swarm-agent outliving the run.
// This process is a child subreaper: a child the orchestrator failed to reap would be re-parented
// here and stay visible in /proc. Domains 114..116 and 124 (114 again for the stopped node: cases run one by one).
#include <catch2/catch.hpp>

#include <sys/prctl.h>

#include <algorithm>

#include "dds_test_support.hpp"

using namespace swarmsim::dds::test;

namespace {

constexpr int kInterrupted = 130;  // swarm's exit code after SIGINT/SIGTERM (orchestrator/cli/commands.hpp)
constexpr double kGraceS = 3.0;      // docs/DDS.md section 5: SIGTERM to every node, 3 s, then SIGKILL
constexpr auto kCeiling = 60s;       // polled, not a timing claim: a teardown that hangs ends here (finish() -> -1)

struct Started {
  SwarmRun run;
  std::vector<pid_t> children;  // swarm-plant and the swarm-agents, as spawned by the orchestrator
};

// Starts a long crossing (60 s of sim time: many wall seconds in lockstep) and returns once every
// process is ready and the run has ticked for a while.
Started start_mid_run(const TempDir& dir, int domain, bool own_group) {
  REQUIRE(::prctl(PR_SET_CHILD_SUBREAPER, 1) == 0);
  const fs::path file = scenario_copy(dir, "crossing-k5-0.5", 60.0);
  Started s{start_swarm(dir, "run", file, dds_args("cyclone", domain), dir / "tmp", own_group), {}};
  INFO(read_file(s.run.stderr_file));
  REQUIRE(wait_for_text(s.run.stderr_file, "processes ready after", *s.run.process, 30s));
  s.children = children_of(s.run.process->pid());
  std::string names;
  for (pid_t c : s.children) names += cmdline_of(c) + "\n";
  INFO(names);
  REQUIRE(s.children.size() == 3);  // the plant and two agents
  CHECK(std::count_if(s.children.begin(), s.children.end(),
                      [](pid_t c) { return cmdline_of(c).find("swarm-agent --id") != std::string::npos; }) == 2);
  CHECK(std::count_if(s.children.begin(), s.children.end(),
                      [](pid_t c) { return cmdline_of(c).find("swarm-plant") != std::string::npos; }) == 1);
  std::this_thread::sleep_for(300ms);
  REQUIRE(s.run.process->running());  // still mid-run
  return s;
}

// Nothing of the run is left: no results (not even .partial staging), no scenario file, no process.
void check_nothing_left(const TempDir& dir, const Started& s) {
  CHECK_FALSE(fs::exists(s.run.out_dir));
  const fs::path results = s.run.out_dir.parent_path();
  if (fs::exists(results)) CHECK(dir_entries(results).empty());
  CHECK(dir_entries(dir / "tmp").empty());
  for (pid_t c : s.children) {
    INFO("child " << c << " " << cmdline_of(c));
    CHECK_FALSE(exists(c));
  }
  for (pid_t c : s.children)  // clean up after a failed check: orphans are ours now
    if (exists(c)) {
      ::kill(c, SIGKILL);
      ::waitpid(c, nullptr, 0);
    }
}

void check_signal(int sig, int domain, bool to_group) {
  TempDir dir("teardown");
  Started s = start_mid_run(dir, domain, to_group);
  const auto t0 = Clock::now();
  if (to_group)
    ::kill(-s.run.process->pid(), sig);  // a terminal's Ctrl-C: every process of the group gets it
  else
    s.run.process->signal(sig);
  const int rc = s.run.process->finish(kCeiling);
  const double took = std::chrono::duration<double>(Clock::now() - t0).count();
  INFO(read_file(s.run.stderr_file));
  INFO("signal -> exit " << took << " s");
  CHECK(rc == kInterrupted);  // -1 if it was still running at the ceiling
  CHECK(read_file(s.run.stderr_file).find("interrupted; no results written") != std::string::npos);
  check_nothing_left(dir, s);
}

}  // namespace

TEST_CASE("SIGINT to swarm run mid-run: exit 130, nothing left", "[dds][process]") { check_signal(SIGINT, 114, false); }

TEST_CASE("SIGTERM to swarm run mid-run: exit 130, nothing left", "[dds][process]") { check_signal(SIGTERM, 115, false); }

TEST_CASE("Ctrl-C to the whole process group mid-run: exit 130, nothing left", "[dds][process]") {
  check_signal(SIGINT, 116, true);
}

TEST_CASE("a node that cannot take SIGTERM (stopped) is SIGKILLed after the 3 s grace: exit 130, nothing left",
          "[dds][process]") {
  TempDir dir("teardown-stopped");
  Started s = start_mid_run(dir, 114, false);
  const auto agent = std::find_if(s.children.begin(), s.children.end(), [](pid_t c) {
    return cmdline_of(c).find("swarm-agent --id") != std::string::npos;
  });
  REQUIRE(agent != s.children.end());
  ::kill(*agent, SIGSTOP);  // SIGTERM stays pending on a stopped process; only SIGKILL ends it
  const auto t0 = Clock::now();
  s.run.process->signal(SIGINT);
  const int rc = s.run.process->finish(kCeiling);
  const double took = std::chrono::duration<double>(Clock::now() - t0).count();
  INFO(read_file(s.run.stderr_file));
  INFO("signal -> exit " << took << " s");
  CHECK(rc == kInterrupted);  // without the SIGKILL the stopped agent is never reaped: -1 at the ceiling
  CHECK(read_file(s.run.stderr_file).find("interrupted; no results written") != std::string::npos);
  CHECK(took >= kGraceS);  // the launcher waited out the grace before the SIGKILL (a lower bound: load only adds)
  check_nothing_left(dir, s);
}

TEST_CASE("kill -9 of swarm run mid-run: every node ends by itself (--die-with-parent)", "[dds][process]") {
  TempDir dir("orchestrator-killed");
  Started s = start_mid_run(dir, 124, false);
  s.run.process->signal(SIGKILL);
  CHECK(s.run.process->finish(10s) == 128 + SIGKILL);
  // The nodes are re-parented to this subreaper; each must get SIGTERM from the kernel and exit.
  // Bound: an agent's shutdown flushes wait for acks from the dead orchestrator (Status, Command,
  // ErrorState: 3 x 2 s), and Cyclone lingers up to 1 s deleting each of those writers: 9 s, + margin.
  const auto deadline = Clock::now() + 15s;
  std::vector<pid_t> left = s.children;
  while (!left.empty() && Clock::now() < deadline) {
    std::erase_if(left, [](pid_t c) { return ::waitpid(c, nullptr, WNOHANG) == c; });
    std::this_thread::sleep_for(10ms);
  }
  std::string names;
  for (pid_t c : left) names += cmdline_of(c) + "\n";
  INFO("still running:\n" << names);
  CHECK(left.empty());
  for (pid_t c : left) {
    ::kill(c, SIGKILL);
    ::waitpid(c, nullptr, 0);
  }
  CHECK_FALSE(fs::exists(s.run.out_dir));
}
