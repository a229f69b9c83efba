// `swarm run --backend dds --secure DIR` (docs/SECURITY.md): a secured lockstep run writes the same
// trajectories.csv and links.json as the inproc run, byte for byte, on Fast DDS and on Cyclone DDS;
// --vendor mixed is refused; a missing identity is named. Domains 130..132.
#include <catch2/catch.hpp>

#include <cstdio>

#include <nlohmann/json.hpp>

#include "security_test_support.hpp"

using namespace swarmsim::security::test;

TEST_CASE("security: a secured run equals the unsecured one byte for byte (fast, cyclone)", "[security][process]") {
  TempDir dir("sec-run");
  make_security(dir / "sec", 2);
  const fs::path file = scenario_copy(dir, "crossing-k5-0.5", 3.0);
  REQUIRE(run_swarm(dir, "inproc", file, {"--quiet"}) == 0);
  const std::string ref_traj = read_file(dir / "results/inproc/trajectories.csv");
  REQUIRE(std::count(ref_traj.begin(), ref_traj.end(), '\n') > 3 * 200);  // a whole run: 2 drones x 600 ticks
  const std::pair<const char*, int> runs[] = {{"fast", 130}, {"cyclone", 131}};
  for (const auto& [vendor, domain] : runs) {
    SwarmRun r;
    auto args = dds_args(vendor, domain);
    args.insert(args.end(), {"--quiet", "--secure", (dir / "sec").string()});
    const int rc = run_swarm(dir, std::string("secure-") + vendor, file, args, &r);
    INFO(vendor << "\n" << read_file(r.stderr_file));
    REQUIRE(rc == 0);
    CHECK(read_file(r.out_dir / "trajectories.csv") == ref_traj);
    CHECK(read_file(r.out_dir / "links.json") == read_file(dir / "results/inproc/links.json"));
    const auto m = nlohmann::json::parse(read_file(r.out_dir / "metrics.json"));
    for (const auto& p : m["processes"]) CHECK(p["ok"] == true);
    std::printf("security run %s: secured, discovery %.3f s, wall %.3f s, trajectories equal inproc\n", vendor,
                m["discovery_s"].get<double>(), m["wall_time_s"].get<double>());
  }
}

TEST_CASE("security: --secure --vendor mixed is refused; a missing identity is named", "[security][process]") {
  TempDir dir("sec-refuse");
  make_security(dir / "sec1", 1);  // agent 1 only: the crossing has agents 1 and 2
  const fs::path file = scenario_copy(dir, "crossing-k5-0.5", 1.0);
  SwarmRun mixed;
  auto args = dds_args("mixed", 132);
  args.insert(args.end(), {"--secure", (dir / "sec1").string()});
  CHECK(run_swarm(dir, "mixed", file, args, &mixed) != 0);
  CHECK(read_file(mixed.stderr_file).find("--secure --vendor mixed: refused") != std::string::npos);
  CHECK_FALSE(fs::exists(mixed.out_dir));

  SwarmRun missing;
  args = dds_args("cyclone", 132);
  args.insert(args.end(), {"--secure", (dir / "sec1").string()});
  CHECK(run_swarm(dir, "missing", file, args, &missing) != 0);
  const std::string err = read_file(missing.stderr_file);
  INFO(err);
  CHECK(err.find("agent-2.pem does not exist") != std::string::npos);
  CHECK_FALSE(fs::exists(missing.out_dir));
}
