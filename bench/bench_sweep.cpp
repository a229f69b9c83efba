// Sweep throughput: runs per second of the §4.3 crossing over thesis-tcp (26.49 s simulated each),
// forked with jobs = 1 and 2, in this process one after the other (no fork, the baseline), and the
// pool's own cost with a RunOne that does nothing.
// Counter `runs_per_s` (wall clock). Run: build/bench/swarmsim_bench_sweep
#include <benchmark/benchmark.h>

#include "swarmsim/scenario/load.hpp"
#include "swarmsim/sweep/sweep.hpp"

using namespace swarmsim;

namespace {

constexpr int kRunsPerIteration = 16;

sweep::SweepPlan crossing_plan() {
  const Scenario s =
      load_scenario_file(std::string(SWARMSIM_SOURCE_DIR) + "/scenarios/stress/crossing-tcp-k5-0.5.yaml");
  return sweep::make_plan(s, {{"delay", {0.1, 0.25}}}, kRunsPerIteration / 2);
}

void BM_SweepForked(benchmark::State& st) {
  const sweep::SweepPlan plan = crossing_plan();
  sweep::PoolOptions opt;
  opt.jobs = static_cast<int>(st.range(0));
  std::int64_t runs = 0, failed = 0;
  for (auto _ : st) {
    sweep::run_sweep(plan, sweep::run_inproc_one, opt, [&](std::size_t, const sweep::RunResult& r) {
      ++runs;
      failed += r.ok ? 0 : 1;
    });
  }
  st.counters["runs_per_s"] = benchmark::Counter(double(runs), benchmark::Counter::kIsRate);
  st.counters["failed"] = double(failed);
}
BENCHMARK(BM_SweepForked)->ArgName("jobs")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

void BM_SweepSequentialInProcess(benchmark::State& st) {
  const sweep::SweepPlan plan = crossing_plan();
  std::int64_t runs = 0;
  for (auto _ : st) sweep::run_sequential(plan, sweep::run_inproc_one, [&](std::size_t, const sweep::RunResult&) { ++runs; });
  st.counters["runs_per_s"] = benchmark::Counter(double(runs), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SweepSequentialInProcess)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

// The pool's own cost per run: fork, pipe, result line, reap, with a RunOne that does nothing.
void BM_PoolOverheadPerRun(benchmark::State& st) {
  const std::vector<Scenario> runs(kRunsPerIteration, crossing_plan().runs.front().scenario);
  const sweep::RunOne nothing = [](const Scenario&) {
    sweep::RunResult r;
    r.ok = true;
    return r;
  };
  sweep::PoolOptions opt;
  opt.jobs = 1;
  std::int64_t n = 0;
  for (auto _ : st) sweep::run_forked(runs, nothing, opt, [&](std::size_t, const sweep::RunResult&) { ++n; });
  st.counters["runs_per_s"] = benchmark::Counter(double(n), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PoolOverheadPerRun)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

}  // namespace

BENCHMARK_MAIN();
