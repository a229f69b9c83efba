// What a kill -9 of the orchestrator leaves, and who cleans it (docs/DDS.md section 5): every node
// exits at once (--die-with-parent; no writer lingers), in real time as in lockstep; the next run
// removes the dead orchestrator's scratch directory; the next Fast DDS udp-shm run removes the shared-memory
// segments of the killed processes. Domains 192..196.
#include <catch2/catch.hpp>

#include <sys/prctl.h>
#include <sys/stat.h>

#include <set>

#include "dds_test_support.hpp"

using namespace swarmsim::dds::test;

namespace {

using Clock = std::chrono::steady_clock;

// Seconds from now until every pid has exited (reaped here: this process is their subreaper).
double exit_time(std::vector<pid_t> left, std::chrono::seconds ceiling) {
  const auto t0 = Clock::now();
  while (!left.empty() && Clock::now() - t0 < ceiling) {
    std::erase_if(left, [](pid_t c) { return ::waitpid(c, nullptr, WNOHANG) == c; });
    std::this_thread::sleep_for(5ms);
  }
  for (pid_t c : left) {
    ::kill(c, SIGKILL);
    ::waitpid(c, nullptr, 0);
  }
  return left.empty() ? std::chrono::duration<double>(Clock::now() - t0).count() : 1e9;
}

// Names with that prefix, each with its inode: a file removed and made again under its name is another file.
std::set<std::pair<std::string, ino_t>> entries(const fs::path& dir, const std::string& prefix) {
  std::set<std::pair<std::string, ino_t>> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    struct stat st {};
    if (e.path().filename().string().rfind(prefix, 0) == 0 && ::lstat(e.path().c_str(), &st) == 0)
      out.insert({e.path().filename().string(), st.st_ino});
  }
  return out;
}

// Starts a 60 s crossing, waits until it runs, kills the orchestrator with SIGKILL (its nodes first, with
// `nodes_too`); returns its nodes.
std::vector<pid_t> kill_orchestrator(const TempDir& dir, const std::string& tag, std::vector<std::string> args,
                                     bool nodes_too = false) {
  REQUIRE(::prctl(PR_SET_CHILD_SUBREAPER, 1) == 0);
  const fs::path file = scenario_copy(dir, "crossing-k5-0.5", 60.0);
  SwarmRun r = start_swarm(dir, tag, file, std::move(args), dir / "tmp");
  INFO(read_file(r.stderr_file));
  REQUIRE(wait_for_text(r.stderr_file, "processes ready after", *r.process, 30s));
  std::this_thread::sleep_for(500ms);
  const std::vector<pid_t> nodes = children_of(r.process->pid());
  REQUIRE(nodes.size() == 3);
  if (nodes_too)
    for (pid_t c : nodes) ::kill(c, SIGKILL);  // no orderly exit: their segments and ports stay
  r.process->signal(SIGKILL);
  REQUIRE(r.process->finish(10s) == 128 + SIGKILL);
  return nodes;
}

}  // namespace

TEST_CASE("kill -9 of the orchestrator: every node exits within a second, real time and lockstep, both vendors", "[dds][process]") {
  const struct {
    const char *vendor, *time;
    int domain;
  } cases[] = {{"cyclone", "realtime", 192}, {"cyclone", "lockstep", 193}, {"fast", "realtime", 196}};
  for (const auto& c : cases) {
    TempDir dir(std::string("orphans-") + c.vendor + "-" + c.time);
    auto args = dds_args(c.vendor, c.domain);
    args.insert(args.end(), {"--time", c.time});
    const auto nodes = kill_orchestrator(dir, c.time, args);
    const double took = exit_time(nodes, 30s);
    WARN(c.vendor << ", " << c.time << ": the nodes exited " << took << " s after the orchestrator's kill -9");
    CHECK(took < 1.0);  // a stopped node neither flushes nor lingers (each lingering writer held 1 s)
  }
}

TEST_CASE("kill -9 of the orchestrator: the next run removes its scratch directory", "[dds][process]") {
  TempDir dir("orphans-scratch");
  exit_time(kill_orchestrator(dir, "killed", dds_args("cyclone", 194)), 30s);
  const auto left = entries(dir / "tmp", "swarmsim-run.");
  REQUIRE(left.size() == 1);  // the scenario file and links of the killed run
  // Unlocked (its owner is dead) and, as sim::remove_abandoned_dirs asks, unchanged for longer than
  // sim::kAbandonedAfterS (10 s): made to look an hour old.
  fs::last_write_time(dir / "tmp" / left.begin()->first,
                      fs::file_time_type::clock::now() - std::chrono::hours(1));
  const fs::path file = scenario_copy(dir, "crossing-k5-0.5", 0.1);
  SwarmRun next;
  REQUIRE(run_swarm(dir, "next", file, dds_args("cyclone", 194), &next) == 0);
  CHECK(entries(dir / "tmp", "swarmsim-run.").empty());  // the killed one's removed, the next one's own too
}

TEST_CASE("Fast DDS udp-shm: the shared memory of killed processes is removed by the next participant",
          "[dds][process][shm]") {
  TempDir dir("orphans-shm");
  const auto before = entries("/dev/shm", "fastrtps_");
  auto args = dds_args("fast", 195);
  args.insert(args.end(), {"--fast-transport", "udp-shm"});
  exit_time(kill_orchestrator(dir, "killed", args, true), 30s);
  std::set<std::pair<std::string, ino_t>> left;
  for (const auto& n : entries("/dev/shm", "fastrtps_"))
    if (!before.count(n)) left.insert(n);
  REQUIRE(!left.empty());
  std::this_thread::sleep_for(11s);  // older than the 10 s a file being created may stay unlocked
  const fs::path file = scenario_copy(dir, "crossing-k5-0.5", 0.1);
  SwarmRun next;
  REQUIRE(run_swarm(dir, "next", file, args, &next) == 0);
  // Segments (fastrtps_<16 hex>, one per participant) are removed by the next participant. Ports
  // (fastrtps_port<N>) are not asserted: the next run's discovery opens every index's port, and Fast DDS
  // takes a dead listener's port over itself, so their files come and go with the next runs.
  std::size_t segments = 0;
  for (const auto& n : left) {
    if (n.first.rfind("fastrtps_port", 0) == 0) continue;
    ++segments;
    INFO(n.first << " is left after the next run");
    CHECK_FALSE(entries("/dev/shm", "fastrtps_").count(n));
  }
  CHECK(segments >= 4);  // one per participant: the plant's, the agents' and the orchestrator's
  CHECK(entries("/dev/shm", "fast_datasharing_").empty());  // data sharing is off: no files without a lock
}
