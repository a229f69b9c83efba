// Common random numbers across sweep points (docs/NETEM.md section 1: "One delay draw and (best_effort)
// one loss draw are made per sample whatever happens, so sweeping one parameter leaves the other decisions
// unchanged"; each link's delay and loss draws are separate sub-streams of the seed). A sweep point is the
// scenario with the key set on the default link and every override (docs/STRESS.md), run with the same
// seed; here each point is one `swarm run` (inproc), whose links.json gives the per-link outcome.
// Points that differ only in `delay` or `jitter.sigma` must lose exactly the same number of samples on
// every link (and send the same); a different seed must not (else the equality would prove nothing).
#include <catch2/catch.hpp>

#include <map>
#include <utility>

#include <nlohmann/json.hpp>

#include "../dds/dds_test_support.hpp"

using namespace swarmsim::dds::test;
using nlohmann::json;

namespace {

// trio-hover for 10 s (2000 ticks), lossy best-effort links with normal jitter: 20 % loss on the default
// link, 40 % on 1 -> 2. A sweep of `delay` or `jitter.sigma` sets the key on the default and the override.
fs::path point(const TempDir& dir, const std::string& tag, double delay, double sigma) {
  const std::string d = std::to_string(delay), sg = std::to_string(sigma);
  std::string text = replace_line(read_file(std::string(SWARMSIM_SOURCE_DIR) + "/scenarios/faults/trio-hover.yaml"),
                                  "duration:", "duration: 10");
  text = replace_line(text, "  default: ideal",
                      "  default: {mode: best_effort, loss: 0.2, delay: " + d + ", jitter: {dist: normal, sigma: " + sg +
                          "}}\n  overrides:\n    - {from: 1, to: 2, loss: 0.4, delay: " + d +
                          ", jitter: {dist: normal, sigma: " + sg + "}}");
  const fs::path p = dir / (tag + ".yaml");
  write_file(p, text);
  return p;
}

// (from, to) -> (sent, lost, delivered) of links.json.
using Outcome = std::map<std::pair<int, int>, std::tuple<long, long, long>>;
Outcome run_point(const TempDir& dir, const std::string& tag, double delay, double sigma, int seed) {
  SwarmRun r;
  REQUIRE(run_swarm(dir, tag, point(dir, tag, delay, sigma), {"--quiet", "--no-trajectories", "--seed", std::to_string(seed)},
                    &r) == 0);
  Outcome o;
  for (const auto& l : json::parse(read_file(r.out_dir / "links.json")))
    o[{l.at("from").get<int>(), l.at("to").get<int>()}] = {l.at("sent").get<long>(), l.at("lost").get<long>(),
                                                          l.at("delivered").get<long>()};
  return o;
}

}  // namespace

TEST_CASE("sweep points differing only in delay or jitter lose the same samples on every link (same seed)",
          "[sweep][netem]") {
  TempDir dir("crn");
  const Outcome base = run_point(dir, "d0.02-s0.001", 0.02, 0.001, 1);
  REQUIRE(base.size() == 6);  // every directed link of 3 drones
  long total_lost = 0;
  for (const auto& [link, o] : base) {
    INFO("link " << link.first << " -> " << link.second);
    CHECK(std::get<0>(o) == 2000);  // inproc: one sample per tick
    // Loss p per sample, within 5 binomial sigma (p = 0.4 on 1 -> 2, else 0.2).
    const double p = link == std::make_pair(1, 2) ? 0.4 : 0.2;
    CHECK(std::abs(std::get<1>(o) - 2000 * p) <= 5 * std::sqrt(2000 * p * (1 - p)));
    total_lost += std::get<1>(o);
  }
  for (const auto& [tag, delay, sigma] : {std::tuple{"d0-s0.001", 0.0, 0.001}, std::tuple{"d0.2-s0.001", 0.2, 0.001},
                                          std::tuple{"d0.02-s0.02", 0.02, 0.02}, std::tuple{"d0.5-s0.05", 0.5, 0.05}}) {
    INFO("point " << tag << " against delay 0.02, sigma 0.001");
    const Outcome o = run_point(dir, tag, delay, sigma, 1);
    REQUIRE(o.size() == base.size());
    for (const auto& [link, b] : base) {
      INFO("link " << link.first << " -> " << link.second);
      CHECK(std::get<0>(o.at(link)) == std::get<0>(b));  // sent
      CHECK(std::get<1>(o.at(link)) == std::get<1>(b));  // lost: the same loss draws
      // What is not lost is delivered unless still in flight at the end (at most delay + 5 sigma late).
      CHECK(std::get<2>(o.at(link)) <= std::get<0>(b) - std::get<1>(b));
      CHECK(std::get<2>(o.at(link)) >= std::get<0>(b) - std::get<1>(b) - static_cast<long>((delay + 5 * sigma) / 0.005) - 2);
    }
  }
  // Another seed draws other losses: on 6 links of 2000 samples the counts cannot all agree by chance.
  const Outcome other = run_point(dir, "seed2", 0.02, 0.001, 2);
  int equal = 0;
  for (const auto& [link, b] : base) equal += std::get<1>(other.at(link)) == std::get<1>(b) ? 1 : 0;
  CHECK(equal < 6);
  CHECK(total_lost > 0);
}
