// `swarm run --backend dds --attach`: the orchestrator spawns only swarm-plant and prints, per
// drone, the swarm-agent command line to start by hand; started from here with exactly those
// arguments, the agents join and the run equals inproc byte for byte; two agents with one id are refused.
// Domains 117..119 and 128.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "dds_test_support.hpp"

using namespace swarmsim::dds::test;

namespace {

// late_s > 0: agent 2 starts that long after agent 1 (a late joiner): the run waits for it and starts
// both at tick 0, the first tick boundary after every agent is ready (docs/FAULTS.md).
void check_attach(const std::string& vendor, int domain, double late_s = 0.0) {
  TempDir dir("attach-" + vendor);
  const fs::path file = scenario_copy(dir, "crossing-k5-0.5", 3.0);
  REQUIRE(run_swarm(dir, "inproc", file, {"--quiet"}) == 0);
  auto args = dds_args(vendor, domain);
  args.push_back("--attach");
  SwarmRun run = start_swarm(dir, "attach", file, args, dir / "tmp");
  REQUIRE(wait_for_text(run.stderr_file, "waiting for agent 2: ", *run.process, 20s));
  const std::string err = read_file(run.stderr_file);
  INFO(err);
  // Only the plant is the orchestrator's child.
  const auto children = children_of(run.process->pid());
  REQUIRE(children.size() == 1);
  CHECK(wait_for_exec(children[0], "swarm-plant", 5s));
  std::vector<std::unique_ptr<Process>> agents;
  for (int id : {1, 2}) {
    const auto argv = printed_command(err, id);
    REQUIRE(argv.size() > 2);
    CHECK(argv[0] == kAgent);
    CHECK(argv[1] == "--id");
    CHECK(argv[2] == std::to_string(id));
    CHECK(err.find("--domain " + std::to_string(domain)) != std::string::npos);
    Process::Options po;
    po.out = dir / ("agent" + std::to_string(id) + ".out");
    po.err = dir / ("agent" + std::to_string(id) + ".err");
    if (id == 2 && late_s > 0) {
      std::this_thread::sleep_for(std::chrono::duration<double>(late_s));
      REQUIRE(run.process->running());  // still waiting: nothing has started without agent 2
      CHECK(read_file(run.stderr_file).find("processes ready") == std::string::npos);
    }
    agents.push_back(std::make_unique<Process>(argv, po));
  }
  const int rc = run.process->finish(kRunTimeout);
  const int rc1 = agents[0]->finish(20s), rc2 = agents[1]->finish(20s);  // they end by themselves after the last tick
  INFO(read_file(run.stderr_file) << "\nagent 1 exit " << rc1 << ": " << read_file(dir / "agent1.err") << "\nagent 2 exit "
                                  << rc2 << ": " << read_file(dir / "agent2.err"));
  REQUIRE(rc == 0);
  CHECK(rc1 == 0);
  CHECK(rc2 == 0);
  CHECK(read_file(run.out_dir / "trajectories.csv") == read_file(dir / "results/inproc/trajectories.csv"));
  CHECK(read_file(run.out_dir / "links.json") == read_file(dir / "results/inproc/links.json"));
}

}  // namespace

TEST_CASE("--attach with agents started by hand equals inproc: cyclone", "[dds][process]") { check_attach("cyclone", 118); }

TEST_CASE("--attach with agents started by hand equals inproc: fast", "[dds][process]") { check_attach("fast", 119); }

TEST_CASE("--attach, agent 2 started 2 s after agent 1: admitted at tick 0, equals inproc", "[dds][process][faults]") {
  check_attach("cyclone", 117, 2.0);
}

TEST_CASE("--attach with two agents claiming one drone id: the run is refused, naming both", "[dds][process][faults]") {
  TempDir dir("attach-duplicate");
  const fs::path file = scenario_copy(dir, "crossing-k5-0.5", 3.0);
  auto args = dds_args("cyclone", 128);
  args.push_back("--attach");
  SwarmRun run = start_swarm(dir, "attach", file, args, dir / "tmp");
  REQUIRE(wait_for_text(run.stderr_file, "waiting for agent 2: ", *run.process, 20s));
  const std::string err = read_file(run.stderr_file);
  std::vector<std::unique_ptr<Process>> agents;
  for (int id : {1, 1, 2}) {
    const auto argv = printed_command(err, id);
    REQUIRE(argv.size() > 2);
    agents.push_back(std::make_unique<Process>(argv, Process::Options{}));
  }
  const int rc = run.process->finish(kRunTimeout);
  const std::string out = read_file(run.stderr_file);
  INFO(out);
  CHECK(rc == 1);  // the run failed (orchestrator/cli/commands.hpp)
  CHECK(out.find("duplicate agent 1: pid ") != std::string::npos);
  const bool both_named = out.find(std::to_string(agents[0]->pid())) != std::string::npos &&
                          out.find(std::to_string(agents[1]->pid())) != std::string::npos;
  CHECK(both_named);
  // Found before t = 0: nothing written. Found just after (the second claim can arrive at any time): the
  // run stops, and what it recorded is written marked failed.
  if (fs::exists(run.out_dir))
    CHECK(nlohmann::json::parse(read_file(run.out_dir / "metrics.json")).at("verdict").at("status") == "failed");
}
