// docs/FAULTS.md, "Two processes claiming one drone (or the plant): the orchestrator compares the
// participant of every Status of a process; a second one is refused naming both pids and participants
// (...), exit 1. Found before t = 0 nothing is written; found after (...) the ticks recorded are written
// marked failed." The plant case: `swarm run --attach` spawns its plant; a second swarm-plant is started
// by hand on the same domain, partition and run id (the agents' printed command lines give them), then
// the agents. Domain 217.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "dds_test_support.hpp"

using namespace swarmsim::dds::test;

TEST_CASE("a second swarm-plant in the same run is refused, naming both pids", "[dds][process][faults]") {
  TempDir dir("duplicate-plant");
  const fs::path file = scenario_copy(dir, "crossing-k5-0.5", 3.0);
  auto args = dds_args("cyclone", 217);
  args.push_back("--attach");
  SwarmRun run = start_swarm(dir, "attach", file, args, dir / "tmp");
  REQUIRE(wait_for_text(run.stderr_file, "waiting for agent 2: ", *run.process, 20s));
  const std::string err = read_file(run.stderr_file);
  pid_t own_plant = -1;  // the launcher's (a forked child shows the launcher's command line until its exec)
  for (const auto until = Clock::now() + 10s; own_plant < 0 && Clock::now() < until; std::this_thread::sleep_for(10ms))
    for (pid_t c : children_of(run.process->pid()))
      if (cmdline_of(c).find("swarm-plant") != std::string::npos) own_plant = c;
  REQUIRE(own_plant > 0);
  // The plant's command line: agent 1's without --id and --stats-dir (options swarm-plant lacks).
  const auto agent1 = printed_command(err, 1);
  REQUIRE(agent1.size() > 2);
  std::vector<std::string> plant{kPlant};
  for (std::size_t i = 1; i < agent1.size(); ++i) {
    if (agent1[i] == "--id" || agent1[i] == "--stats-dir" || agent1[i] == "--fault-stall-at-tick") {
      ++i;
      continue;
    }
    plant.push_back(agent1[i]);
  }
  Process second(plant, Process::Options{dir / "plant2.out", dir / "plant2.err", {}, false});
  std::this_thread::sleep_for(300ms);
  std::vector<std::unique_ptr<Process>> agents;
  for (int id : {1, 2}) agents.push_back(std::make_unique<Process>(printed_command(err, id), Process::Options{}));
  const int rc = run.process->finish(kRunTimeout);
  const std::string out = read_file(run.stderr_file);
  INFO(out << "\nsecond plant: " << read_file(dir / "plant2.err"));
  CHECK(rc == 1);  // refused: the run failed
  const auto at = out.find("duplicate plant");
  REQUIRE(at != std::string::npos);
  const std::string line = out.substr(at, out.find('\n', at) - at);
  CHECK(line.find("pid " + std::to_string(own_plant)) != std::string::npos);
  CHECK(line.find("pid " + std::to_string(second.pid())) != std::string::npos);
  CHECK(line.find("both claim it") != std::string::npos);
  // Two distinct participants named.
  std::size_t n = 0;
  for (std::size_t p = line.find("(participant "); p != std::string::npos; p = line.find("(participant ", p + 1)) ++n;
  CHECK(n == 2);
  // Before t = 0 nothing is written; after, what was recorded, marked failed.
  if (fs::exists(run.out_dir))
    CHECK(nlohmann::json::parse(read_file(run.out_dir / "metrics.json")).at("verdict").at("status") == "failed");
}
