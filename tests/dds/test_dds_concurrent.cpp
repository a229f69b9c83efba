// Two `swarm run --backend dds` at once on one machine: on one domain (separated only by the
// partition swarmsim.<run-id>) and on two domains. Both complete and each equals its own inproc
// run byte for byte; the two scenarios use the same drone ids with different links, so a sample
// crossing from one run into the other would change the other's trajectories. Domains 109..113.
#include <catch2/catch.hpp>

#include "dds_test_support.hpp"

using namespace swarmsim::dds::test;

namespace {

struct Pair {
  fs::path a, b;  // scenario files
  std::string vendor;
  int domain_a, domain_b;
  std::chrono::milliseconds b_after{0};  // start b this long after a
};

void run_pair(const TempDir& dir, const Pair& p) {
  REQUIRE(run_swarm(dir, "inproc-a", p.a, {"--quiet"}) == 0);
  REQUIRE(run_swarm(dir, "inproc-b", p.b, {"--quiet"}) == 0);
  REQUIRE(read_file(dir / "results/inproc-a/trajectories.csv") != read_file(dir / "results/inproc-b/trajectories.csv"));
  SwarmRun a = start_swarm(dir, "dds-a", p.a, dds_args(p.vendor, p.domain_a), dir / "tmp");
  std::this_thread::sleep_for(p.b_after);
  SwarmRun b = start_swarm(dir, "dds-b", p.b, dds_args(p.vendor, p.domain_b), dir / "tmp");
  const int rc_a = a.process->finish(kRunTimeout);
  const int rc_b = b.process->finish(kRunTimeout);
  INFO("a: " << read_file(a.stderr_file) << "\nb: " << read_file(b.stderr_file));
  REQUIRE(rc_a == 0);
  REQUIRE(rc_b == 0);
  CHECK(read_file(a.out_dir / "trajectories.csv") == read_file(dir / "results/inproc-a/trajectories.csv"));
  CHECK(read_file(b.out_dir / "trajectories.csv") == read_file(dir / "results/inproc-b/trajectories.csv"));
  CHECK(read_file(a.out_dir / "links.json") == read_file(dir / "results/inproc-a/links.json"));
  CHECK(read_file(b.out_dir / "links.json") == read_file(dir / "results/inproc-b/links.json"));
}

}  // namespace

TEST_CASE("two runs on one domain are kept apart by their partitions", "[dds][process]") {
  for (const auto& [vendor, domain] : {std::pair{"cyclone", 110}, std::pair{"fast", 111}}) {
    INFO("vendor " << vendor);
    TempDir dir(std::string("same-domain-") + vendor);
    run_pair(dir, {scenario_copy(dir, "crossing-k5-0.5", 3.0), scenario_copy(dir, "crossing-k5-0.5", 3.0, "thesis-tcp"),
                   vendor, domain, domain});
  }
}

TEST_CASE("two runs on two domains", "[dds][process]") {
  TempDir dir("two-domains");
  run_pair(dir, {scenario_copy(dir, "crossing-k5-0.5", 3.0), scenario_copy(dir, "swap8-kavoid", 2.0), "mixed", 112, 113});
}

// The loopback participant index space of a domain is shared by every run on it: the 8-drone run
// (10 participants) starts first and takes indices 0..9; the 2-drone run must still find a free
// index and be announced to (bus_capacity has a floor that covers both).
TEST_CASE("a small run joins a domain a larger run already uses", "[dds][process]") {
  TempDir dir("same-domain-sizes");
  run_pair(dir, {scenario_copy(dir, "swap8-kavoid", 3.0), scenario_copy(dir, "crossing-k5-0.5", 2.0), "cyclone", 109, 109,
                 std::chrono::milliseconds(700)});
}
