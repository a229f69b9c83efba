// The sanity monitor over DDS: the hexagon swap whose lost samples read as zero (stale: zero) is
// flagged the same in a lockstep run over Cyclone as in process, and --fail-on-unphysical exits 7.
// Domain 81 (dds_test_support.hpp lists the others).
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
