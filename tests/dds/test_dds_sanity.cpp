// The sanity monitor over DDS: the hexagon swap whose lost samples read as zero (stale: zero) is
// flagged the same in a lockstep run over Cyclone as in process, and --fail-on-unphysical exits 7. A run
// whose states go non-finite is the same whole, unphysical run over DDS as in process. Domains 81..83
// (dds_test_support.hpp lists the others).
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "dds_test_support.hpp"

using namespace swarmsim::dds::test;

TEST_CASE("the hexagon with stale zero is flagged in inproc and in dds, alike", "[dds][process][sanity]") {
  TempDir dir("sanity");
  const fs::path src = fs::path(SWARMSIM_SOURCE_DIR) / "scenarios/stress/hexagon-swap-stale-zero.yaml";
  const fs::path file = dir / "hexagon.yaml";
  write_file(file, replace_line(read_file(src), "duration:", "duration: 2"));
  SwarmRun in, dds;
  REQUIRE(run_swarm(dir, "inproc", file, {"--quiet", "--fail-on-unphysical"}, &in) == 7);
  auto args = dds_args("cyclone", 81);
  args.insert(args.end(), {"--quiet", "--fail-on-unphysical"});
  REQUIRE(run_swarm(dir, "dds", file, args, &dds) == 7);
  const auto a = nlohmann::json::parse(read_file(in.out_dir / "metrics.json"));
  const auto b = nlohmann::json::parse(read_file(dds.out_dir / "metrics.json"));
  CHECK(a["verdict"]["status"] == "unphysical");
  CHECK(b["verdict"] == a["verdict"]);
  CHECK(a["sanity"] == b["sanity"]);
  CHECK(a["sanity"]["counts"]["flip"].get<int>() > 0);
  CHECK(read_file(dds.out_dir / "trajectories.csv") == read_file(in.out_dir / "trajectories.csv"));
  CHECK(dir_entries(dir / "tmp").empty());  // the run's private scratch directory went with it
}

TEST_CASE("a run whose states go non-finite: the same whole, unphysical run in dds as inproc", "[dds][process][sanity]") {
  // Gusts of sigma 1e300 N on a body of 1e-9 kg: an acceleration beyond any double within the first ticks.
  // Validation accepts it (any finite, positive sigma and mass), as it accepts other diverging scenarios.
  TempDir dir("non-finite");
  std::string text = replace_line(read_file(thesis_scenario("crossing-k5-0.5")), "duration:", "duration: 1");
  text = replace_line(text, "  body:", "  body: {mass: 1e-9, inertia: [0.069e-3, 0.0775e-3, 0.150e-3]}");
  text = replace_line(text, "links:", "gusts: {force_sigma: 1e300, correlation_time: 1}\nlinks:");
  text = text.substr(0, text.find("\nexpect:") + 1);
  const fs::path file = dir / "non-finite.yaml";
  write_file(file, text);
  SwarmRun in;
  REQUIRE(run_swarm(dir, "inproc", file, {"--quiet"}, &in) == 0);
  const auto a = nlohmann::json::parse(read_file(in.out_dir / "metrics.json"));
  REQUIRE(a["verdict"]["status"] == "unphysical");
  REQUIRE(a["verdict"]["whole"] == true);
  REQUIRE(a["sanity"]["counts"]["non_finite_state"].get<int>() > 0);
  for (const auto& [vendor, domain] : {std::pair{"cyclone", 82}, std::pair{"fast", 83}}) {
    INFO(vendor);
    SwarmRun dds;
    auto args = dds_args(vendor, domain);
    args.push_back("--quiet");
    const int rc = run_swarm(dir, std::string("dds-") + vendor, file, args, &dds);
    INFO(read_file(dds.stderr_file));
    CHECK(rc == 0);
    const auto b = nlohmann::json::parse(read_file(dds.out_dir / "metrics.json"));
    CHECK(b["verdict"]["status"] == "unphysical");
    CHECK(b["verdict"]["whole"] == true);
    CHECK(b["verdict"]["lost"].empty());
    CHECK(b["verdict"]["ticks_recorded"] == 200);  // 1 s at 200 Hz: every tick
    CHECK(b["verdict"]["left_physics"] == a["verdict"]["left_physics"]);
    CHECK(a["sanity"] == b["sanity"]);
    CHECK(read_file(dds.out_dir / "trajectories.csv") == read_file(in.out_dir / "trajectories.csv"));
  }
}
