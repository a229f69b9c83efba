// The real-time load estimate (orchestrator/dds/realtime_load.hpp, docs/DDS.md section 9): the
// deliveries a second counted by hand, send_every's share, the vendors' factors, the capacity runs
// of section 9 classified as they went; and `swarm check` / `swarm run --time realtime` refusing a
// swarm this machine cannot hold (exit 3, with the alternatives) before anything starts.
#include <catch2/catch.hpp>

#include <cmath>

#include "dds_test_support.hpp"
#include "swarmsim/dds/machine_cost.hpp"
#include "swarmsim/dds/realtime_load.hpp"
#include "swarmsim/scenario/load.hpp"

using namespace swarmsim;
using namespace swarmsim::dds::test;

namespace {

constexpr int kUsage = 3;  // core/exit_codes.hpp

// n flying drones on a circle of radius n/4 m (no two start within 2 r), `links` as given.
std::string circle(int n, const std::string& links = "", double duration = 1.0) {
  std::string y = "name: circle" + std::to_string(n) + "\nduration: " + std::to_string(duration) +
                  "\nformation: {rho_f: [0, 0, -1.5]}\n" + links + "drones:\n";
  const double r = n / 4.0;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    const std::string x = std::to_string(r * std::cos(a)), yy = std::to_string(r * std::sin(a));
    y += "  - id: " + std::to_string(i + 1) + "\n    reference: [" + x + ", " + yy + ", 0]\n    start: {position: [" + x +
         ", " + yy + ", 0]}\n";
  }
  return y;
}

Scenario circle_scenario(int n, const std::string& links = "") { return load_scenario_string(circle(n, links), "circle"); }

using Result = CommandResult;
Result run(const TempDir& dir, const std::vector<std::string>& argv) { return run_captured(dir, argv, 60s); }

}  // namespace

TEST_CASE("realtime load: deliveries per tick and the fraction of the cores, counted by hand", "[realtime_load]") {
  // N = 16 at 200 Hz: ErrorState 16 x 17, SwarmState 17, Command 32 = 321 a tick (docs/DDS.md 9), 64 200 a
  // second; Cyclone at 2.1 x a 14 us datagram = 29.4 us each (the 29-30 us measured there), on 2 cores.
  const dds::RealtimeLoad l = dds::estimate_realtime_load(circle_scenario(16), "cyclone", "udp", 14.0, 2.0);
  CHECK(l.flying == 16);
  CHECK(l.deliveries_per_tick == Approx(321.0));
  CHECK(l.deliveries_per_s == Approx(64200.0));
  CHECK(l.cost_us == Approx(29.4));
  CHECK(l.load == Approx(64200.0 * 29.4e-6 / 2.0));
  CHECK(l.fit == dds::LoadFit::marginal);  // 0.94: the edge the runs of section 9 found
  CHECK_FALSE(l.range_limited);
  // Twice the cores, half the load; Fast DDS 2.5 x Cyclone's cost per delivery.
  CHECK(dds::estimate_realtime_load(circle_scenario(16), "cyclone", "udp", 14.0, 4.0).load == Approx(l.load / 2));
  CHECK(dds::estimate_realtime_load(circle_scenario(16), "fast", "udp", 14.0, 2.0).cost_us == Approx(14.0 * 2.1 * 2.5));
  CHECK(dds::estimate_realtime_load(circle_scenario(16), "fast", "udp-shm", 14.0, 2.0).cost_us ==
        Approx(14.0 * 2.1 * 2.5 * 1.5));
  CHECK(dds::estimate_realtime_load(circle_scenario(16), "mixed", "udp", 14.0, 2.0).cost_us ==
        Approx(14.0 * (2.1 + 2.1 * 2.5) / 2));
  CHECK_THROWS(dds::estimate_realtime_load(circle_scenario(2), "cyclone", "udp", 0.0, 2.0));
}

TEST_CASE("realtime load: send_every publishes a share of the ticks; range is flagged, not counted", "[realtime_load]") {
  // Every link every 2nd tick: error states on half the ticks. 32 drones: 32 x 33 / 2 + 33 + 64 = 625.
  const dds::RealtimeLoad half = dds::estimate_realtime_load(circle_scenario(32, "links: {default: {send_every: 2}}\n"),
                                                             "cyclone", "udp", 10.0, 2.0);
  CHECK(half.error_state_share == Approx(0.5));
  CHECK(half.deliveries_per_tick == Approx(625.0));
  // Three drones, drone 1's link to 2 every 2nd tick and to 3 every 3rd: drone 1 publishes on ticks
  // 0, 2, 3, 4 of every 6 (4/6); drones 2 and 3 on every tick. Mean share (4/6 + 1 + 1) / 3.
  const std::string links =
      "links:\n  overrides:\n    - {from: 1, to: 2, send_every: 2}\n    - {from: 1, to: 3, send_every: 3}\n";
  const dds::RealtimeLoad mix = dds::estimate_realtime_load(circle_scenario(3, links), "cyclone", "udp", 10.0, 2.0);
  CHECK(mix.error_state_share == Approx((4.0 / 6.0 + 2.0) / 3.0));
  CHECK(mix.deliveries_per_tick == Approx(3 * 4 * mix.error_state_share + 4 + 6));
  const dds::RealtimeLoad ranged =
      dds::estimate_realtime_load(circle_scenario(8, "links: {default: {range: 3}}\n"), "cyclone", "udp", 10.0, 2.0);
  CHECK(ranged.range_limited);
  CHECK(ranged.error_state_share == 1.0);
  CHECK(dds::load_line(ranged).find("range not counted") != std::string::npos);
}

TEST_CASE("realtime load: the capacity runs of docs/DDS.md section 9 fall where they went", "[realtime_load]") {
  // A quiet hour: a 10 us datagram, 2 cores. Cyclone held 12 (0.22 % misses), 16 was the edge (0.49-0.82 %),
  // 20 missed 7 % or lost agents; Fast DDS held 8 (0.29-0.43 %) at its edge and missed 17-18 % at 12.
  auto fit = [](int n, const char* vendor) { return dds::estimate_realtime_load(circle_scenario(n), vendor, "udp", 10.0, 2.0).fit; };
  CHECK(fit(12, "cyclone") == dds::LoadFit::holds);
  CHECK(fit(16, "cyclone") == dds::LoadFit::marginal);
  CHECK(fit(20, "cyclone") == dds::LoadFit::over);
  CHECK(fit(2, "fast") == dds::LoadFit::holds);
  CHECK(fit(8, "fast") == dds::LoadFit::marginal);
  CHECK(fit(12, "fast") == dds::LoadFit::over);
  CHECK(fit(32, "cyclone") == dds::LoadFit::over);
}

TEST_CASE("realtime load: the alternatives name lockstep, the largest swarm that holds, Cyclone, range, send_every",
          "[realtime_load]") {
  const dds::RealtimeLoad l = dds::estimate_realtime_load(circle_scenario(32), "fast", "udp", 10.0, 2.0);
  const std::vector<std::string> alt = dds::load_alternatives(l, "fast");
  std::string all;
  for (const std::string& a : alt) all += a + "\n";
  INFO(all);
  CHECK(all.find("--time lockstep") != std::string::npos);
  CHECK(all.find("--vendor cyclone") != std::string::npos);
  CHECK(all.find("`range`") != std::string::npos);
  CHECK(all.find("send_every") != std::string::npos);
  // The largest N with load <= 0.5 at 52.5 us on 2 cores: N (N + 1) + 3 N + 1 <= 0.5 x 2 / (200 x 52.5e-6) = 95.2,
  // i.e. N^2 + 4 N + 1 <= 95.2: N = 7 (78), not 8 (97).
  CHECK(all.find("up to 7 agents") != std::string::npos);
}

TEST_CASE("realtime load: this machine's datagram cost and cores are measured", "[realtime_load]") {
  const double us = dds::measure_datagram_cpu_us(500);
  CHECK(us > 0.5);    // a syscall pair and a wake-up: never free
  CHECK(us < 1000.0);
  CHECK(dds::usable_cores() >= 1.0);
}

TEST_CASE("swarm check and swarm run refuse a real-time swarm this machine cannot hold, with the alternatives",
          "[realtime_load]") {
  TempDir dir("rtload");
  const fs::path big = dir / "circle100.yaml", small = dir / "circle2.yaml";
  write_file(big, circle(100));
  write_file(small, circle(2));
  // 100 drones: 10 401 deliveries a tick, 2.08 M a second at 2.1 datagrams each: over (load > 1) wherever
  // a datagram costs more than 0.23 us per core (1-15 us on one core here). 2 drones on Fast DDS: 13 a
  // tick, under 0.5 up to 37 us per core.
  const Result c = run(dir, {kSwarm, "check", big.string(), "--backend", "dds", "--time", "realtime"});
  INFO(c.out << c.err);
  CHECK(c.rc == kUsage);
  CHECK(c.out.find("OK ") != std::string::npos);  // the file itself is valid
  CHECK(c.out.find("real time: 100 agents") != std::string::npos);
  CHECK(c.err.find("cannot hold") != std::string::npos);
  CHECK(c.err.find("--time lockstep") != std::string::npos);
  CHECK(c.err.find("fewer drones") != std::string::npos);
  const Result cf = run(dir, {kSwarm, "check", big.string(), "--backend", "dds", "--time", "realtime", "--allow-overload"});
  CHECK(cf.rc == 0);
  CHECK(cf.err.find("over capacity") != std::string::npos);
  const Result ok = run(dir, {kSwarm, "check", small.string(), "--backend", "dds", "--time", "realtime", "--vendor", "fast"});
  INFO(ok.out << ok.err);
  CHECK(ok.rc == 0);
  CHECK(ok.out.find("expected to hold") != std::string::npos);
  CHECK(run(dir, {kSwarm, "check", small.string(), "--time", "realtime"}).rc == kUsage);  // needs --backend dds
  // swarm run: refused before anything starts (no process spawned, nothing written).
  const Result r = run(dir, {kSwarm, "run", big.string(), "--backend", "dds", "--time", "realtime", "--domain", "137",
                             "--out", (dir / "res").string()});
  INFO(r.err);
  CHECK(r.rc == kUsage);
  CHECK(r.err.find("cannot hold") != std::string::npos);
  CHECK(r.err.find("--allow-overload") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "res"));
}
