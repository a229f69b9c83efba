// `swarm run --backend dds --attach`: the orchestrator spawns only swarm-plant and prints, per
// drone, the swarm-agent command line to start by hand; started from here with exactly those
// arguments, the agents join and the run equals inproc byte for byte. Domains 118..119.
#include <catch2/catch.hpp>

#include "dds_test_support.hpp"

using namespace swarmsim::dds::test;

namespace {

void check_attach(const std::string& vendor, int domain) {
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
