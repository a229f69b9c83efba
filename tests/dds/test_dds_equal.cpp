// `swarm run --backend dds` (real processes over Fast DDS, Cyclone DDS, or both) writes the same
// trajectories.csv and links.json as `swarm run --backend inproc`, byte for byte (docs/ARCHITECTURE.md: a
// lockstep run is deterministic and equals inproc to the bit). Domains 100..108, 190..191.
#include <catch2/catch.hpp>

#include <algorithm>

#include <nlohmann/json.hpp>

#include "dds_test_support.hpp"

using namespace swarmsim::dds::test;

namespace {

struct Case {
  const char* scenario;
  double duration_s;
  const char* default_link;  // "" = as shipped (ideal)
  int first_domain;          // + 0 fast, + 1 cyclone, + 2 mixed
};

void check_equal(const Case& c) {
  TempDir dir(std::string("equal-") + c.scenario);
  const fs::path file = scenario_copy(dir, c.scenario, c.duration_s, c.default_link);
  REQUIRE(run_swarm(dir, "inproc", file, {"--quiet"}) == 0);
  const std::string ref_traj = read_file(dir / "results/inproc/trajectories.csv");
  const std::string ref_links = read_file(dir / "results/inproc/links.json");
  // One row per drone per tick plus the header: the reference itself is a whole run.
  const auto rows = std::count(ref_traj.begin(), ref_traj.end(), '\n');
  const auto ref_metrics = nlohmann::json::parse(read_file(dir / "results/inproc/metrics.json"));
  INFO("reference rows " << rows);
  REQUIRE(rows > static_cast<long>(c.duration_s * 200));
  const char* vendors[] = {"fast", "cyclone", "mixed"};
  for (int v = 0; v < 3; ++v) {
    const std::string tag = std::string("dds-") + vendors[v];
    SwarmRun r;
    const int rc = run_swarm(dir, tag, file, dds_args(vendors[v], c.first_domain + v), &r);
    INFO(c.scenario << " " << c.default_link << " vendor " << vendors[v] << "\n" << read_file(r.stderr_file));
    REQUIRE(rc == 0);
    CHECK(read_file(r.out_dir / "trajectories.csv") == ref_traj);
    CHECK(read_file(r.out_dir / "links.json") == ref_links);
    const auto m = nlohmann::json::parse(read_file(r.out_dir / "metrics.json"));
    CHECK(m["backend"] == "dds");
    CHECK(m["vendor"] == vendors[v]);
    CHECK(m["domain_id"] == c.first_domain + v);
    CHECK(m["min_distance"].dump() == ref_metrics["min_distance"].dump());
    for (const auto& p : m["processes"]) CHECK(p["ok"] == true);
  }
}

}  // namespace

TEST_CASE("dds lockstep equals inproc byte for byte: crossing, ideal links", "[dds][process]") {
  check_equal({"crossing-k5-0.5", 3.0, "", 100});
}

TEST_CASE("dds lockstep equals inproc byte for byte: 8-drone swap, ideal links", "[dds][process]") {
  check_equal({"swap8-kavoid", 3.0, "", 103});
}

TEST_CASE("dds lockstep equals inproc byte for byte: crossing through thesis-tcp links", "[dds][process]") {
  // thesis-tcp (docs/NETEM.md): 0.25 s delay, start-up loss 0.5 for 3 s, dropouts, 1 mm quantisation:
  // links.json counts what the seeded link models delivered and dropped, which must agree too.
  TempDir probe("probe");
  const fs::path file = scenario_copy(probe, "crossing-k5-0.5", 4.0, "thesis-tcp");
  REQUIRE(run_swarm(probe, "inproc", file, {"--quiet"}) == 0);
  // The case is only a test of the link path if the link model dropped and delayed something.
  const auto links = nlohmann::json::parse(read_file(probe / "results/inproc/links.json"));
  INFO(links.dump(1));
  REQUIRE(links.size() == 2);
  for (const auto& l : links) {
    CHECK(l["preset"] == "thesis-tcp");
    CHECK(l["retransmissions"].get<int>() > 0);     // start-up loss 0.5 over 3 s of 200 Hz samples
    CHECK(l["reads"]["stale"].get<int>() > 0);      // reads between deliveries
    CHECK(l["latency_s"]["min"].get<double>() >= 0.25);  // the preset's 0.25 s delay
  }
  check_equal({"crossing-k5-0.5", 4.0, "thesis-tcp", 106});
}

// The edge bounds no magnitude (docs/FAULTS.md): dds runs what inproc runs, however far from physics.
TEST_CASE("dds lockstep equals inproc byte for byte: drones 1e-8 m apart, and 2e12 m out", "[dds][process]") {
  TempDir dir("equal-extreme");
  const fs::path base = scenario_copy(dir, "crossing-k5-0.5", 0.5);
  const struct {
    const char* name;
    const char* x1;  // start position of drone 1 (drone 2 at its mirror)
    const char* x2;
    int domain;
  } cases[] = {{"tiny-gap", "[0.5e-8, 0, 0]", "[-0.5e-8, 0, 0]", 190}, {"far-off", "[2e12, 0, 0]", "[-2e12, 0, 0]", 191}};
  for (const auto& c : cases) {
    std::string text = read_file(base);
    text = replace_line(text, "      position: [0.1375, -0.010, 0]", std::string("      position: ") + c.x1);
    text = replace_line(text, "      position: [-0.1375, 0.010, 0]", std::string("      position: ") + c.x2);
    const fs::path file = dir / (std::string(c.name) + ".yaml");
    write_file(file, text);
    SwarmRun ref, dds;
    REQUIRE(run_swarm(dir, std::string(c.name) + "-inproc", file, {"--quiet"}, &ref) == 0);
    const int rc = run_swarm(dir, std::string(c.name) + "-dds", file, dds_args("cyclone", c.domain), &dds);
    INFO(c.name << "\n" << read_file(dds.stderr_file));
    REQUIRE(rc == 0);
    CHECK(read_file(dds.out_dir / "trajectories.csv") == read_file(ref.out_dir / "trajectories.csv"));
    const auto m = nlohmann::json::parse(read_file(dds.out_dir / "metrics.json"));
    for (const auto& [who, counts] : m.at("rejected_at_edge").items())
      for (const auto& [reason, n] : counts.items()) CHECK(n == 0);
  }
}
