// `swarm run --backend dds --secure DIR` (docs/SECURITY.md): a secured lockstep run writes the same
// trajectories.csv and links.json as the inproc run, byte for byte, on Fast DDS and on Cyclone DDS;
// --vendor mixed is refused; a missing identity is named. Domains 130..132, 200. One case per vendor (tags
// [fast], [cyclone], [mixed]): a vendor not built reports SKIPPED.
#include <catch2/catch.hpp>

#include <cstdio>

#include <nlohmann/json.hpp>

#include "security_test_support.hpp"

using namespace swarmsim::security::test;

namespace {

// The crossing (k5 = 0.5, 3 s) inproc, then secured over `vendor` on `domain`: the same bytes.
void secured_equals_inproc(const char* vendor, int domain) {
  TempDir dir(std::string("sec-run-") + vendor);
  make_security(dir / "sec", 2);
  const fs::path file = scenario_copy(dir, "crossing-k5-0.5", 3.0);
  REQUIRE(run_swarm(dir, "inproc", file, {"--quiet"}) == 0);
  const std::string ref_traj = read_file(dir / "results/inproc/trajectories.csv");
  REQUIRE(std::count(ref_traj.begin(), ref_traj.end(), '\n') > 3 * 200);  // a whole run: 2 drones x 600 ticks
  SwarmRun r;
  auto args = dds_args(vendor, domain);
  args.insert(args.end(), {"--quiet", "--secure", (dir / "sec").string()});
  const int rc = run_swarm(dir, std::string("secure-") + vendor, file, args, &r);
  INFO(vendor << "\n" << read_file(r.stderr_file));
  REQUIRE(rc == 0);
  CHECK(read_file(r.out_dir / "trajectories.csv") == ref_traj);
  CHECK(read_file(r.out_dir / "links.json") == read_file(dir / "results/inproc/links.json"));
  const auto m = nlohmann::json::parse(read_file(r.out_dir / "metrics.json"));
  REQUIRE(m["processes"].size() > 0);
  for (const auto& p : m["processes"]) CHECK(p["ok"] == true);
  std::printf("security run %s: secured, discovery %.3f s, wall %.3f s, trajectories equal inproc\n", vendor,
              m["discovery_s"].get<double>(), m["wall_time_s"].get<double>());
}

}  // namespace

TEST_CASE("security: a secured run equals the unsecured one byte for byte (Fast DDS)", "[security][process][fast]") {
  if (skip_unless_ready({swarmsim::bus::Vendor::fast})) return;
  secured_equals_inproc("fast", 130);
}

TEST_CASE("security: a secured run equals the unsecured one byte for byte (Cyclone DDS)",
          "[security][process][cyclone]") {
  if (skip_unless_ready({swarmsim::bus::Vendor::cyclone})) return;
  secured_equals_inproc("cyclone", 131);
}

// Refused before any process starts (no DDS traffic on domain 200).
TEST_CASE("security: --secure --vendor mixed is refused", "[security][process][mixed]") {
  if (skip_unless_ready({swarmsim::bus::Vendor::fast, swarmsim::bus::Vendor::cyclone})) return;
  TempDir dir("sec-refuse-mixed");
  make_security(dir / "sec1", 1);
  const fs::path file = scenario_copy(dir, "crossing-k5-0.5", 1.0);
  SwarmRun mixed;
  auto args = dds_args("mixed", 200);
  args.insert(args.end(), {"--secure", (dir / "sec1").string()});
  CHECK(run_swarm(dir, "mixed", file, args, &mixed) != 0);
  CHECK(read_file(mixed.stderr_file).find("--secure --vendor mixed: refused") != std::string::npos);
  CHECK_FALSE(fs::exists(mixed.out_dir));
}

TEST_CASE("security: a missing identity is named", "[security][process][cyclone]") {
  if (skip_unless_ready({swarmsim::bus::Vendor::cyclone})) return;
  TempDir dir("sec-refuse");
  make_security(dir / "sec1", 1);  // agent 1 only: the crossing has agents 1 and 2
  const fs::path file = scenario_copy(dir, "crossing-k5-0.5", 1.0);
  SwarmRun missing;
  auto args = dds_args("cyclone", 132);
  args.insert(args.end(), {"--secure", (dir / "sec1").string()});
  CHECK(run_swarm(dir, "missing", file, args, &missing) != 0);
  const std::string err = read_file(missing.stderr_file);
  INFO(err);
  // Checked before any process is spawned: who lacks an identity, and the N to give make-security.sh.
  CHECK(err.find("no identity for agent-2 (agent-2.pem is missing)") != std::string::npos);
  CHECK(err.find("scripts/make-security.sh NEW_DIR 2") != std::string::npos);
  CHECK(err.find("processes ready") == std::string::npos);
  CHECK_FALSE(fs::exists(missing.out_dir));
}
