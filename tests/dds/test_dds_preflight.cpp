// What `swarm run --backend dds` refuses before it starts any process: --secure with identities for fewer
// agents than the scenario flies (exit 3, naming the missing identity and the N for scripts/make-security.sh).
// No DDS: the check reads the directory only (the files here are empty stand-ins of the script's).
#include <catch2/catch.hpp>

#include "dds_test_support.hpp"

using namespace swarmsim::dds::test;

TEST_CASE("--secure with identities for agent 1 only, two flying drones: refused before spawning, N named", "[dds][security]") {
  TempDir dir("preflight");
  const fs::path sec = dir / "sec";
  fs::create_directories(sec);
  for (const std::string n : {"plant", "orchestrator", "agent-1"})
    for (const std::string ext : {".pem", ".key", ".permissions.xml", ".permissions.p7s"}) write_file(sec / (n + ext), "");
  for (const char* f : {"ca.pem", "ca.key", "governance.xml", "governance.p7s"}) write_file(sec / f, "");
  const auto t0 = Clock::now();
  Process p({kSwarm, "run", thesis_scenario("crossing-k5-0.5"), "--backend", "dds", "--domain", "43", "--secure",
             sec.string(), "--out", (dir / "out").string()},
            {dir / "out.txt", dir / "err.txt", {}, false});
  const int rc = p.finish(60s);
  const std::string err = read_file(dir / "err.txt");
  INFO(err);
  CHECK(rc == 3);
  CHECK(err.find("no identity for agent-2 (agent-2.pem is missing)") != std::string::npos);
  CHECK(err.find("scripts/make-security.sh NEW_DIR 2") != std::string::npos);
  CHECK(err.find("swarm-plant") == std::string::npos);  // no process was started
  CHECK(err.find("discovery") == std::string::npos);
  CHECK_FALSE(fs::exists(dir / "out"));
  CHECK(Clock::now() - t0 < 20s);  // not a discovery timeout (30 s by default)
}
