// A small real-time dds run (`swarm run --backend dds --time realtime`, 3 drones, Cyclone) holds its
// rate and applies its links in wall time, with links.json from the agents' figures:
// - docs/FAULTS.md "Overload" / docs/DDS.md section 9: realtime.holds_rate is "command deadline misses
//   below 1 %"; this run is far below the capacity (N = 16 on Cyclone), so it must hold.
// - docs/ARCHITECTURE.md section 3 (real time): the agents read their link models "at the wall time since
//   t0 (a sample is readable once its modelled delay has passed)". So a sample's latency is its modelled
//   delay exactly, but the age of the data used is the wall time of the read minus the send time:
//   more than the delay (the agent reads after the tick's state arrived), less than a tick more (it
//   reads within its tick). In lockstep it would be the delay exactly.
// - docs/NETEM.md: samples sent in the last `delay` before the last read are still in flight; a
//   reliable_fifo link never loses (it retransmits, p / (1 - p) per sample); best_effort loses p.
// Domain 213. Wall-clock sensitive: RUN_SERIAL.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <utility>

#include <nlohmann/json.hpp>

#include "dds_test_support.hpp"

using namespace swarmsim::dds::test;
using nlohmann::json;

TEST_CASE("a small real-time dds run holds its rate and applies its links in wall time", "[dds][process][realtime]") {
  TempDir dir("rt-links");
  constexpr double kTick = 0.005, kDuration = 4.0;
  constexpr int kTicks = 800;  // 4 s at 200 Hz
  // trio-hover (3 drones hovering, repulsion on), 4 s, reliable default link with a 20 ms delay (the
  // ErrorState QoS follows it: RELIABLE KEEP_LAST 200, so every sample reaches the receiver's model);
  // 1 -> 2 best_effort with 20 % loss, 3 -> 2 reliable with 10 % loss (retransmitted after 50 ms),
  // 2 -> 3 a 100 ms delay.
  std::string text = replace_line(read_file(std::string(SWARMSIM_SOURCE_DIR) + "/scenarios/faults/trio-hover.yaml"),
                                  "duration:", "duration: 4");
  text = replace_line(text, "  default: ideal",
                      "  default: {mode: reliable_fifo, delay: 0.02}\n"
                      "  overrides:\n"
                      "    - {from: 1, to: 2, mode: best_effort, loss: 0.2}\n"
                      "    - {from: 3, to: 2, loss: 0.1, rto: 0.05}\n"
                      "    - {from: 2, to: 3, delay: 0.1}");
  const fs::path file = dir / "trio-rt.yaml";
  write_file(file, text);
  struct Cfg {
    double delay, loss;
    bool reliable;
  };
  std::map<std::pair<int, int>, Cfg> cfg;
  for (int i = 1; i <= 3; ++i)
    for (int j = 1; j <= 3; ++j)
      if (i != j) cfg[{i, j}] = {0.02, 0.0, true};
  cfg[{1, 2}] = {0.02, 0.2, false};
  cfg[{3, 2}] = {0.02, 0.1, true};
  cfg[{2, 3}] = {0.1, 0.0, true};

  // The rate depends on the machine: on a 2-core host shared with builds (load average 4 and more) the
  // same run missed 2-44 % of the commands in 7 of 14 runs. Up to five attempts; the first that
  // holds its rate is checked, and a run that did not hold it must say so (holds_rate false).
  SwarmRun r;
  json m;
  for (int attempt = 1; attempt <= 5; ++attempt) {
    auto args = dds_args("cyclone", 213);
    args.insert(args.end(), {"--time", "realtime", "--quiet"});
    const int rc = run_swarm(dir, "rt" + std::to_string(attempt), file, args, &r);
    INFO(read_file(r.stderr_file));
    REQUIRE(rc == 0);
    m = json::parse(read_file(r.out_dir / "metrics.json"));
    const json& rt = m.at("realtime");
    const double miss = rt.at("command_deadline_miss_fraction").get<double>();
    CHECK(rt.at("holds_rate").get<bool>() == (miss < 0.01));
    if (miss < 0.01) break;
    WARN("attempt " << attempt << ": " << 100 * miss << " % command deadline misses; load average "
                    << read_file("/proc/loadavg"));
  }
  CHECK(m["verdict"]["status"] == "ok");
  CHECK(m["ticks"] == kTicks);
  CHECK(m["duration_s"] == kDuration);

  // The rate held: command deadline misses below the documented 1 %, and holds_rate says so.
  const json& rt = m.at("realtime");
  INFO(rt.dump(1));
  const double miss = rt.at("command_deadline_miss_fraction").get<double>();
  CHECK(miss >= 0.0);
  CHECK(miss < 0.01);
  CHECK(rt.at("holds_rate") == true);
  CHECK(rt.at("holds_rate").get<bool>() == (miss < 0.01));
  std::map<int, json> agents;
  for (const auto& a : rt.at("agents")) agents[a.at("id").get<int>()] = a;
  CHECK(agents.size() == 3);
  for (const auto& [id, a] : agents) {
    // Every tick is run or skipped (skipped: a newer state had come).
    CHECK(a.at("ticks").get<int>() + a.at("skipped").get<int>() == kTicks);
    CHECK(a.at("ticks").get<int>() > kTicks / 2);
  }

  // links.json: one entry per directed link, each as its link config says, in wall time.
  const json links = json::parse(read_file(r.out_dir / "links.json"));
  REQUIRE(links.size() == cfg.size());
  for (const auto& l : links) {
    const int from = l.at("from").get<int>(), to = l.at("to").get<int>();
    INFO("link " << from << " -> " << to << ": " << l.dump());
    REQUIRE(cfg.count({from, to}) == 1);
    const Cfg c = cfg.at({from, to});
    CHECK(l.at("mode") == (c.reliable ? "reliable_fifo" : "best_effort"));
    const long sent = l.at("sent").get<long>(), delivered = l.at("delivered").get<long>(),
               lost = l.at("lost").get<long>();
    const long in_flight = std::lround(c.delay / kTick);  // sent in the last `delay` before the last read
    // Each agent reads each incoming link once per tick it runs.
    REQUIRE(agents.count(to) == 1);
    CHECK(l.at("reads").at("total").get<long>() == agents.at(to).at("ticks").get<long>());
    CHECK(l.at("reads").at("fresh").get<long>() + l.at("reads").at("stale").get<long>() +
              l.at("reads").at("no_data").get<long>() ==
          l.at("reads").at("total").get<long>());
    // The sender publishes one sample per tick it runs (ticks it skipped send nothing).
    REQUIRE(agents.count(from) == 1);
    const long sender_ticks = agents.at(from).at("ticks").get<long>();
    CHECK(sent <= sender_ticks);
    CHECK(delivered + lost <= sent);
    if (c.reliable) {
      // RELIABLE transport: every sample the sender published reaches the model, but possibly the last
      // few (still on the wire at the receiver's last tick). Never lost.
      CHECK(sent >= sender_ticks - 3);
      CHECK(lost == 0);
    }
    if (c.loss == 0.0) {
      CHECK(lost == 0);
      CHECK(l.at("retransmissions") == 0);
      // A constant delay: every delivered sample exactly `delay` late (to the ns).
      CHECK(l.at("latency_s").at("min").get<double>() == Approx(c.delay).margin(1e-9));
      CHECK(l.at("latency_s").at("max").get<double>() == Approx(c.delay).margin(1e-9));
      // Delivered: sent at t_k with t_k + delay <= the last read, which is within tick 799.
      CHECK(delivered >= sent - in_flight - 1);
      CHECK(delivered <= kTicks - in_flight + 2);
      // Wall time: the age of the data used is more than the delay (read after the tick's state came)
      // and, the agent reading within its tick, less than a tick more in the median.
      const double age_median = l.at("age_used_s").at("median").get<double>();
      CHECK(age_median > c.delay * (1 + 1.0 / 256));  // beyond the log histogram's resolution
      CHECK(age_median < c.delay + kTick);
      CHECK(l.at("age_used_s").at("max").get<double>() > c.delay);
    } else if (!c.reliable) {
      // best_effort: i.i.d. loss p per sample, within 5 binomial sigma.
      const double n = static_cast<double>(sent), p = c.loss;
      CHECK(std::abs(lost - n * p) <= 5 * std::sqrt(n * p * (1 - p)));
      CHECK(l.at("retransmissions") == 0);
    } else {
      // reliable_fifo: never lost; a geometric number of retransmissions per sample, mean p / (1 - p),
      // variance p / (1 - p)^2; and a retransmitted sample arrives at least rto late.
      const double n = static_cast<double>(sent), p = c.loss;
      const long retx = l.at("retransmissions").get<long>();
      CHECK(std::abs(retx - n * p / (1 - p)) <= 5 * std::sqrt(n * p / ((1 - p) * (1 - p))));
      CHECK(l.at("latency_s").at("min").get<double>() == Approx(c.delay).margin(1e-9));
      CHECK(l.at("latency_s").at("max").get<double>() >= c.delay + 0.05 - 1e-9);
    }
  }
  for (const auto& p : m.at("processes")) CHECK(p.at("ok") == true);
}
