// `swarm run --backend dds --vendor fast --fast-transport tcp`: every process on Fast DDS's TCPv4
// transport. A lockstep run writes the same trajectories.csv as inproc, byte for byte (docs/ARCHITECTURE.md), and
// the combinations TCP cannot serve (a Cyclone process, another network) are refused before anything
// starts, with one line naming the option and exit code 3 (usage). Domains 125..126.
#include <catch2/catch.hpp>

#include <algorithm>

#include <nlohmann/json.hpp>

#include "dds_test_support.hpp"

using namespace swarmsim::dds::test;

namespace {

std::vector<std::string> tcp_args(const std::string& vendor, int domain) {
  auto a = dds_args(vendor, domain);
  a.insert(a.end(), {"--fast-transport", "tcp"});
  return a;
}

}  // namespace

TEST_CASE("dds lockstep over Fast DDS TCPv4 equals inproc byte for byte: crossing", "[dds][process][tcp]") {
  TempDir dir("equal-tcp");
  const fs::path file = scenario_copy(dir, "crossing-k5-0.5", 3.0);
  REQUIRE(run_swarm(dir, "inproc", file, {"--quiet"}) == 0);
  const std::string ref = read_file(dir / "results/inproc/trajectories.csv");
  REQUIRE(std::count(ref.begin(), ref.end(), '\n') > 3 * 200);  // a whole run: a row per drone per tick
  // Fast DDS 2.9's TCP discovery sometimes never completes ("discovery timed out", docs/DDS.md, not ours
  // to fix; on this machine 3 of 5 single-drone runs failed so, and 2 of 2 attempts in one suite run):
  // that one known failure, and only it, is tried again, up to five attempts in all.
  SwarmRun r;
  int rc = -1;
  for (int attempt = 1; attempt <= 5; ++attempt) {
    auto args = tcp_args("fast", 125);
    args[std::find(args.begin(), args.end(), "--discovery-timeout") - args.begin() + 1] = "15";
    rc = run_swarm(dir, "tcp" + std::to_string(attempt), file, args, &r);
    if (rc == 0 || read_file(r.stderr_file).find("discovery timed out") == std::string::npos) break;
    WARN("attempt " << attempt << ": Fast DDS TCP discovery failed (known, docs/DDS.md): " << read_file(r.stderr_file));
  }
  INFO(read_file(r.stderr_file));
  REQUIRE(rc == 0);
  CHECK(read_file(r.out_dir / "trajectories.csv") == ref);
  CHECK(read_file(r.out_dir / "links.json") == read_file(dir / "results/inproc/links.json"));
  const auto m = nlohmann::json::parse(read_file(r.out_dir / "metrics.json"));
  CHECK(m["vendor"] == "fast");
  CHECK(m["fast_transport"] == "tcp");
  for (const auto& p : m["processes"]) CHECK(p["ok"] == true);
}

TEST_CASE("--fast-transport tcp with a Cyclone process or another network is a usage error", "[dds][process][tcp]") {
  TempDir dir("tcp-usage");
  const fs::path file = scenario_copy(dir, "crossing-k5-0.5", 1.0);
  struct Bad {
    std::vector<std::string> args;
    std::string names;
  };
  const Bad cases[] = {
      {tcp_args("cyclone", 126), "--vendor fast"},
      {tcp_args("mixed", 126), "--vendor fast"},
      {[] { auto a = tcp_args("fast", 126); a.insert(a.end(), {"--network", "system"}); return a; }(), "--network loopback"},
  };
  int k = 0;
  for (const Bad& b : cases) {
    SwarmRun r;
    const int rc = run_swarm(dir, "bad" + std::to_string(k++), file, b.args, &r);
    const std::string err = read_file(r.stderr_file);
    INFO(err);
    CHECK(rc == 3);
    CHECK(std::count(err.begin(), err.end(), '\n') == 1);  // one line
    CHECK(err.find("--fast-transport tcp") != std::string::npos);
    CHECK(err.find(b.names) != std::string::npos);
    CHECK_FALSE(fs::exists(r.out_dir));  // nothing written, nothing started
  }
}
