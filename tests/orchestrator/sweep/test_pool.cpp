// The forked pool: crashes become `failed` rows while the others complete; a stop kills the
// children; forked rows equal the rows of the same runs made one by one in this process.
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <map>
#include <sstream>
#include <thread>

#include "sweep_fixtures.hpp"
#include "swarmsim/sweep/stats.hpp"
#include "swarmsim/sweep/sweep.hpp"

using namespace swarmsim;
using namespace swarmsim::sweep;
using Catch::Matchers::Contains;

namespace {

// Splits one CSV line (RFC 4180 quotes) into cells.
std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out{""};
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') out.back() += '"', ++i;
      else if (c == '"') quoted = false;
      else out.back() += c;
    } else if (c == '"') quoted = true;
    else if (c == ',') out.emplace_back();
    else if (c != '\n') out.back() += c;
  }
  return out;
}

// Seeds 13..16 fail in four different ways; the others report values computed from the scenario.
RunResult synthetic(const Scenario& s) {
  const double delay = s.links.default_link.delay_s;
  switch (s.seed) {
    case 13: std::abort();
    case 14: std::raise(SIGSEGV); break;
    case 15: throw std::runtime_error("boom, with a comma");
    case 16: for (;;) ::pause();
    default: break;
  }
  RunResult r;
  r.ok = true;
  r.min_distance = delay + 0.001 * double(s.seed);
  r.min_distance_t = 0.1 * double(s.seed);
  r.verdict.collisions = delay > 0.15 ? 2 : 0;
  r.verdict.status = delay > 0.15 ? "collided" : "ok";
  r.rms_modified = {{1, delay, double(s.seed), 0.5}, {2, 0.25, 0.125, delay}};
  r.max_tilt_deg = 10.0 * delay;
  return r;
}

bool no_children_left() {
  errno = 0;
  return ::waitpid(-1, nullptr, WNOHANG) == -1 && errno == ECHILD;
}

}  // namespace

SCENARIO("children that abort, segfault, throw or hang give failed rows; the rest complete", "[sweep]") {
  Scenario base = sweep_test::short_tcp_crossing(1.0);
  base.seed = 10;
  const SweepPlan plan = make_plan(base, {{"delay", {0.1, 0.2}}}, 8);  // seeds 10..17
  REQUIRE(plan.runs.size() == 16);
  PoolOptions opt;
  opt.jobs = 2;
  opt.timeout_s = 3.0;  // the hang's bound; the other children take ~1 ms, far inside it even on a loaded machine
  Results results(plan.runs.size());
  std::map<std::size_t, int> reported;
  const bool complete = run_sweep(plan, synthetic, opt, [&](std::size_t i, const RunResult& r) {
    ++reported[i];
    results[i] = r;
  });
  REQUIRE(complete);
  CHECK(no_children_left());
  REQUIRE(reported.size() == 16);
  for (const auto& [i, n] : reported) CHECK(n == 1);
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    const RunSpec& spec = plan.runs[i];
    const RunResult& r = *results[i];
    INFO("seed " << spec.seed << " delay " << spec.values[0] << ": " << r.error);
    const auto row = cells(csv_row(plan, i, r));
    CHECK(row.size() == cells(csv_header(plan)).size());
    if (spec.seed >= 13 && spec.seed <= 16) {
      CHECK_FALSE(r.ok);
      CHECK(row[2] == "failed");
      if (spec.seed == 13) CHECK_THAT(r.error, Contains("SIGABRT"));
      if (spec.seed == 14) CHECK_THAT(r.error, Contains("SIGSEGV"));
      if (spec.seed == 15) CHECK(r.error == "exception: boom, with a comma");
      if (spec.seed == 15) CHECK(row.back() == "exception: boom, with a comma");
      if (spec.seed == 16) CHECK_THAT(r.error, Contains("timeout after 3 s (killed)"));  // docs/STRESS.md wording
      if (spec.seed == 16) CHECK(r.wall_time_s >= 3.0);  // killed no earlier than --timeout (a lower bound)
    } else {
      CHECK(r.ok);
      CHECK(row[2] == r.verdict.status);
      CHECK(r.min_distance == spec.values[0] + 0.001 * double(spec.seed));  // the bits survive the pipe
      CHECK(r.min_distance_t == 0.1 * double(spec.seed));
      CHECK(r.collided() == (spec.values[0] > 0.15));
      CHECK(r.rms_modified == synthetic(spec.scenario).rms_modified);
    }
  }
  THEN("the summary aggregates per grid point, Wilson over the runs that did not fail") {
    std::istringstream in(summary_csv(plan, results));
    std::string header, p0, p1;
    std::getline(in, header);
    std::getline(in, p0);
    std::getline(in, p1);
    CHECK(header == "delay,runs,failed,collided,p_collision,p_collision_lo95,p_collision_hi95,"
                    "min_distance_min,min_distance_median,min_distance_max,unphysical,beyond_actuator_limits,"
                    "incomplete,safe");
    const auto a = cells(p0), b = cells(p1);
    CHECK(a[0] == "0.1");
    CHECK((a[1] == "8" && a[2] == "4" && a[3] == "0" && a[4] == "0"));
    CHECK(std::stod(a[6]) == Approx(wilson_interval(0, 4).hi).epsilon(1e-12));
    CHECK((b[3] == "4" && b[4] == "1"));
    // ok seeds 10, 11, 12, 17 at delay 0.2: 0.210, 0.211, 0.212, 0.217
    CHECK(std::stod(b[7]) == Approx(0.210).epsilon(1e-12));
    CHECK(std::stod(b[8]) == Approx(0.2115).epsilon(1e-12));
    CHECK(std::stod(b[9]) == Approx(0.217).epsilon(1e-12));
  }
}

TEST_CASE("a stop request kills the running children and reports nothing more", "[sweep]") {
  std::vector<Scenario> runs(10, sweep_test::short_tcp_crossing(1.0));
  std::atomic<bool> stop{false};
  PoolOptions opt;
  opt.jobs = 2;
  opt.stop = &stop;
  std::size_t reported = 0;
  const auto t0 = std::chrono::steady_clock::now();
  constexpr auto kSlow = std::chrono::seconds(60);
  const RunOne slow = [&](const Scenario& s) {
    if (s.seed != 1) std::this_thread::sleep_for(kSlow);
    RunResult r;
    r.ok = true;
    return r;
  };
  for (Scenario& s : runs) s.seed = 2;
  runs[0].seed = 1;  // the only quick run
  const bool complete = run_forked(runs, slow, opt, [&](std::size_t, const RunResult&) {
    ++reported;
    stop = true;
  });
  CHECK_FALSE(complete);
  CHECK(reported == 1);
  // Killed, not waited for: a pool that let a running child finish could not return before its 60 s sleep.
  CHECK(std::chrono::steady_clock::now() - t0 < kSlow / 2);
  CHECK(no_children_left());
}

SCENARIO("forked rows equal the rows of the same runs made sequentially in this process", "[sweep]") {
  GIVEN("a short thesis-tcp crossing over k_avoid x delay, two seeds") {
    const Scenario base = sweep_test::short_tcp_crossing(3.0);
    const SweepPlan plan = make_plan(base, {{"k_avoid", {0, 0.5}}, {"delay", {0.1, 0.3}}}, 2);
    const auto without_wall_time = [&](std::size_t i, RunResult r) {
      r.wall_time_s = 0.0;
      return csv_row(plan, i, r);
    };
    std::vector<std::string> forked(plan.runs.size()), sequential(plan.runs.size());
    PoolOptions opt;
    opt.jobs = 2;
    REQUIRE(run_sweep(plan, run_inproc_one, opt,
                      [&](std::size_t i, const RunResult& r) { forked[i] = without_wall_time(i, r); }));
    run_sequential(plan, run_inproc_one, [&](std::size_t i, const RunResult& r) { sequential[i] = without_wall_time(i, r); });
    THEN("every row is identical, and the runs really differ between points") {
      for (std::size_t i = 0; i < plan.runs.size(); ++i) {
        INFO(sequential[i]);
        CHECK(cells(forked[i])[3] != "failed");  // the verdict's status, after k_avoid, delay, seed
        CHECK(forked[i] == sequential[i]);
      }
      CHECK(cells(sequential[0])[6] != cells(sequential[7])[6]);  // min_distance of two different points
      CHECK(cells(sequential[4])[15] != cells(sequential[5])[15]);  // rms_modified_1_x of two seeds, k_avoid > 0
    }
  }
}

TEST_CASE("sweep.csv columns: keys, seed, status, figures, per-drone (4.15) per axis, error", "[sweep]") {
  const SweepPlan plan = make_plan(sweep_test::short_tcp_crossing(1.0), {{"k_avoid", {0.5}}, {"loss", {0.1}}}, 1);
  CHECK(csv_header(plan) ==
        "k_avoid,loss,seed,status,whole,ticks_recorded,min_distance,min_distance_t,collided,collisions,"
        "left_physics,beyond_actuator_limits,controller_degraded,under_resolved,safe,"
        "rms_modified_1_x,rms_modified_1_y,rms_modified_1_z,rms_modified_2_x,rms_modified_2_y,rms_modified_2_z,"
        "max_tilt_deg,wall_time_s,error\n");
  RunResult failed;
  failed.error = "signal SIGSEGV (Segmentation fault)";
  failed.wall_time_s = 0.5;
  CHECK(csv_row(plan, 0, failed) == "0.5,0.1,1,failed,,,,,,,,,,,,,,,,,,,0.5,signal SIGSEGV (Segmentation fault)\n");
}
