// A stalled orchestrator: `swarm run --backend dds` stopped (SIGSTOP) for 200 ms mid-run, then
// continued, as a loaded machine's scheduler may do. The run should still complete and equal inproc.
// The collector's readers keep a bounded history (KEEP_LAST 64), so the plant must not run ahead of
// what the orchestrator has recorded: it waits for the orchestrator's Clock acknowledgements
// (kLockstepWindow). Without that this run lost samples and failed with "no progress". Domain 123.
#include <catch2/catch.hpp>

#include "dds_test_support.hpp"

using namespace swarmsim::dds::test;

TEST_CASE("the orchestrator stalled for 200 ms mid-run still collects every tick", "[dds][process]") {
  TempDir dir("stall");
  const fs::path file = scenario_copy(dir, "crossing-k5-0.5", 20.0);
  REQUIRE(run_swarm(dir, "inproc", file, {"--quiet"}) == 0);
  SwarmRun run = start_swarm(dir, "dds", file, dds_args("cyclone", 123), dir / "tmp");
  REQUIRE(wait_for_text(run.stderr_file, "processes ready after", *run.process, 30s));
  std::this_thread::sleep_for(300ms);
  REQUIRE(run.process->running());
  run.process->signal(SIGSTOP);
  std::this_thread::sleep_for(200ms);
  run.process->signal(SIGCONT);
  const int rc = run.process->finish(kRunTimeout);
  INFO(read_file(run.stderr_file));
  REQUIRE(rc == 0);
  CHECK(read_file(run.out_dir / "trajectories.csv") == read_file(dir / "results/inproc/trajectories.csv"));
}
