// Speed of the pure libraries and of the inproc backend.
//   controller step for 1, 7, 31 neighbours; one plant RK4 step; inproc real-time factor of the
//   thesis crossing and of the 8-drone swap with and without trajectories; cost against N.
// Counter `rtf` = simulated seconds per wall second (the real-time factor).
#include <benchmark/benchmark.h>

#include <cmath>

#include "swarmsim/agent/controller.hpp"
#include "swarmsim/plant/dynamics.hpp"
#include "swarmsim/sim/inproc.hpp"
#include "formation.hpp"

using namespace swarmsim;
using swarmsim::bench::grid_expansion;
using swarmsim::bench::thesis;

namespace {

void BM_ControllerStep(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  agent::ControllerConfig cfg;
  cfg.p_r_F = Vec3(0.0, 0.0, 0.0);
  cfg.gains.k_avoid = 0.5;
  agent::Controller c(cfg);
  std::vector<agent::NeighbourView> nb;
  for (int j = 0; j < n; ++j) {
    const double a = 2.0 * 3.14159265358979323846 * j / n;
    nb.push_back({j + 2, Vec3(std::cos(a), std::sin(a), 0.1 * j), Vec3(0.1, -0.05, 0.02), Vec3(0.01, 0.02, -0.03)});
  }
  DroneState x;
  x.rho_W = Vec3(0.1, -0.2, -1.0);
  x.v_W = Vec3(0.3, 0.1, -0.2);
  x.q_WB = Quat(Eigen::AngleAxisd(0.1, Vec3(1, 2, 3).normalized()));
  x.w_B = Vec3(0.2, -0.1, 0.05);
  double t = 0.0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(c.update(x, nb, t));
    t += 0.005;
  }
}
BENCHMARK(BM_ControllerStep)->Arg(1)->Arg(7)->Arg(31);

void BM_PlantStep(benchmark::State& st) {
  DroneState x;
  x.rho_W = Vec3(0.0, 0.0, -1.5);
  x.q_WB = Quat(Eigen::AngleAxisd(0.2, Vec3(0, 1, 0)));
  x.w_B = Vec3(0.1, 0.2, 0.3);
  const BodyParams b;
  const Command u{b.mass_kg * kGravity, Vec3(1e-5, -2e-5, 3e-6)};
  for (auto _ : st) {
    x = plant::rk4_step(x, u, 0.001, b);
    benchmark::DoNotOptimize(x);
  }
}
BENCHMARK(BM_PlantStep);

void run_scenario(benchmark::State& st, const Scenario& s, bool record) {
  sim::InprocOptions opt;
  for (auto _ : st) {
    sim::TrajectorySink traj;  // in memory, as the CLI's file sink buffers before each write
    opt.trajectories = record ? &traj : nullptr;
    benchmark::DoNotOptimize(sim::run_inproc(s, opt));
  }
  st.counters["rtf"] = benchmark::Counter(s.duration_s * st.iterations(), benchmark::Counter::kIsRate);
  st.counters["drones"] = static_cast<double>(s.drones.size());
}

void BM_InprocCrossing(benchmark::State& st) { run_scenario(st, thesis("crossing-k5-0.5"), st.range(0)); }
BENCHMARK(BM_InprocCrossing)->ArgName("trajectories")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_InprocSwap8(benchmark::State& st) { run_scenario(st, thesis("swap8-kavoid"), st.range(0)); }
BENCHMARK(BM_InprocSwap8)->ArgName("trajectories")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// Cost against N (no trajectories, 5 s): all-to-all, so per tick O(N^2) in the repulsion sums.
void BM_InprocGrid(benchmark::State& st) { run_scenario(st, grid_expansion(static_cast<int>(st.range(0)), 5.0), false); }
BENCHMARK(BM_InprocGrid)->ArgName("N")->Arg(2)->Arg(4)->Arg(8)->Arg(16)->Arg(32)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
