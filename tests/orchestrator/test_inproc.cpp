// The inproc backend: determinism, equality with a loop written without links, feedforward.
#include <catch2/catch.hpp>

#include "swarmsim/plant/dynamics.hpp"
#include "swarmsim/scenario/load.hpp"
#include "swarmsim/sim/inproc.hpp"
#include "swarmsim/scenario/setup.hpp"
#include "swarmsim/sim/trajectory_csv.hpp"

using namespace swarmsim;

namespace {
Scenario thesis(const std::string& name) {
  return load_scenario_file(std::string(SWARMSIM_SOURCE_DIR) + "/scenarios/thesis/" + name + ".yaml");
}
}  // namespace

TEST_CASE("two runs of one scenario and seed are byte-identical", "[sim]") {
  Scenario s = thesis("crossing-k5-0.5");
  s.duration_s = 5.0;
  sim::TrajectorySink ta, tb;
  const sim::RunOutput a = sim::run_inproc(s, {.trajectories = &ta, .stop = nullptr, .on_frame = {}});
  const sim::RunOutput b = sim::run_inproc(s, {.trajectories = &tb, .stop = nullptr, .on_frame = {}});
  REQUIRE(ta.text().size() > 1000);
  CHECK(ta.text() == tb.text());
  nlohmann::json ma = a.metrics, mb = b.metrics;
  for (auto* m : {&ma, &mb}) {
    m->erase("wall_time_s");
    m->erase("realtime_factor");
  }
  CHECK(ma.dump() == mb.dump());
}

TEST_CASE("an ideal-link inproc run equals a loop that hands every agent the true neighbour errors",
          "[sim]") {
  // The independent loop: no Inbox, no netem; neighbours' p_je, v_je straight from the truth.
  Scenario s = thesis("crossing-k5-0.5");
  s.duration_s = 3.0;
  sim::TrajectorySink traj;
  const sim::RunOutput run = sim::run_inproc(s, {.trajectories = &traj, .stop = nullptr, .on_frame = {}});

  std::vector<agent::Controller> ctl;
  std::vector<DroneState> x;
  for (const DroneSpec& d : s.drones) {
    ctl.emplace_back(swarmsim::controller_config(s, d));
    x.push_back(d.initial);
  }
  std::string csv = sim::trajectory_csv_header();
  const std::int64_t K = swarmsim::tick_count(s);
  for (std::int64_t k = 0; k < K; ++k) {
    const double t = swarmsim::tick_time(s, k);
    sim::TickFrame f;
    f.k = k;
    f.t = t;
    std::vector<ErrorState> e;
    for (std::size_t i = 0; i < x.size(); ++i) e.push_back(ctl[i].error_state(x[i], t));
    for (std::size_t i = 0; i < x.size(); ++i) {
      std::vector<agent::NeighbourView> v;
      for (std::size_t j = 0; j < x.size(); ++j)
        if (j != i) v.push_back({s.drones[j].id, s.drones[j].p_r_F, e[j].p_e_F, e[j].v_e_F});
      const agent::ControlOutput c = ctl[i].update(x[i], v, t);
      sim::DroneTick dt;
      dt.id = s.drones[i].id;
      dt.x = x[i];
      dt.u = c.command;
      dt.e = e[i];
      dt.status = c.status;
      f.drones.push_back(dt);
    }
    sim::append_trajectory_rows(f, csv);
    for (std::size_t i = 0; i < x.size(); ++i)
      for (int m = 0; m < swarmsim::substeps_per_tick(s); ++m)
        x[i] = plant::rk4_step(x[i], f.drones[i].u, swarmsim::tick_s(s) / swarmsim::substeps_per_tick(s), s.drones[i].body);
  }
  CHECK(traj.text() == csv);
}

TEST_CASE("the agent's feedforward converges to the full-information one at first order in the tick", "[sim]") {
  // Feedforward::agent differs from ::full only by the backward difference of omega_d, an O(tick)
  // error C h + D h^2 + ..., so halving the tick halves the gap: g(h) / g(h/2) = 2 + O(h).
  auto gap = [](double rate_hz) {
    Scenario s = thesis("virtual-k5-1");
    s.duration_s = 4.0;
    s.control_rate_hz = rate_hz;
    s.plant_rate_hz = 5 * rate_hz;
    s.feedforward = Feedforward::agent;
    const double d_agent = sim::run_inproc(s).metrics["min_distance"]["value"].get<double>();
    s.feedforward = Feedforward::full;
    const double d_full = sim::run_inproc(s).metrics["min_distance"]["value"].get<double>();
    return std::abs(d_agent - d_full);
  };
  const double g200 = gap(200.0), g400 = gap(400.0), g800 = gap(800.0);
  const double r1 = g200 / g400, r2 = g400 / g800;
  WARN("min d_12 agent vs full: |diff| = " << g200 << " / " << g400 << " / " << g800
                                           << " m at 200 / 400 / 800 Hz; ratios " << r1 << ", " << r2);
  REQUIRE(g800 > 0.0);  // the two modes must differ at all, else the ratios say nothing
  // 2(1 + x) / (1 + x / 2) with x = D h / C: [1.8, 2.2] admits a second-order part up to a fifth of the first.
  CHECK(r1 >= 1.8);
  CHECK(r1 <= 2.2);
  CHECK(r2 >= 1.8);
  CHECK(r2 <= 2.2);
  // The O(h) remainder of the ratio shrinks with h: the 5 ms tick is already in the asymptotic range.
  CHECK(std::abs(r2 - 2.0) < std::abs(r1 - 2.0));
}

TEST_CASE("a run checks its stop flag every tick", "[sim]") {
  Scenario s = thesis("crossing-k5-0");
  std::atomic<bool> stop{false};
  sim::InprocOptions opt;
  opt.stop = &stop;
  int frames = 0;
  opt.on_frame = [&](const sim::TickFrame&) {
    if (++frames == 10) stop = true;
  };
  CHECK_THROWS_AS(sim::run_inproc(s, opt), sim::Interrupted);
  CHECK(frames == 10);
}

TEST_CASE("links.json written from the links' text is the dump(2) of their JSON, byte for byte", "[sim]") {
  // Links of several kinds: the measured TCP link (losses, retransmissions, a start-up, zeros read while
  // it stalls), a scheduled outage, ideal links shared by their receivers, a stale: zero link.
  for (const char* file : {"/scenarios/stress/crossing-tcp-k5-0.5.yaml", "/scenarios/faults/crossing-outage.yaml",
                           "/scenarios/thesis/swap8-kavoid.yaml", "/scenarios/stress/hexagon-swap-stale-zero.yaml"}) {
    Scenario s = load_scenario_file(std::string(SWARMSIM_SOURCE_DIR) + file);
    s.duration_s = 3.0;
    const sim::RunOutput run = sim::run_inproc(s);
    std::string written;
    run.links.write([&](std::string_view piece) { written += piece; });
    const nlohmann::json entries = run.links.json();
    REQUIRE(entries.size() >= 2);
    CHECK(written == entries.dump(2));
    CHECK(nlohmann::json::parse(written) == entries);
  }
}
