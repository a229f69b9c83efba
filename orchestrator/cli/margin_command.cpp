// `swarm margin FILE --vary KEY`: the smallest value of KEY at which the scenario first collides
// (any of --seeds seeds), by bisection over forked runs. Assumes monotonicity (docs/STRESS.md).
#include <sched.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <csignal>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>

#include "commands.hpp"
#include "swarmsim/node/node_cli.hpp"
#include "stop_signal.hpp"
#include "swarmsim/scenario/load.hpp"
#include "swarmsim/sweep/grid.hpp"
#include "swarmsim/sweep/margin.hpp"
#include "swarmsim/sweep/pool.hpp"

namespace swarmsim::cli {

namespace {

struct Stopped {};

struct MarginArgs {
  std::string file;
  std::string key;
  std::optional<double> lo, hi, tol;
  int seeds = 1;
  int probes = 3;
  int jobs = 0;
  double timeout_s = 600.0;
  std::string backend = "inproc";
};

// Default search intervals of the two keys the thesis's stress questions are about.
struct Range {
  double lo, hi, tol;
};
std::optional<Range> default_range(const std::string& key) {
  if (key == "delay") return Range{0.0, 1.0, 0.005};   // [s]
  if (key == "loss") return Range{0.0, 0.95, 0.01};    // reliable_fifo needs loss < 1
  return std::nullopt;
}

int usable_cores() {
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  return 1;
}

std::string kind_text(sweep::MarginKind k, const sweep::MarginOptions& o, double safe, double collides) {
  using sweep::number_text;
  switch (k) {
    case sweep::MarginKind::found:
      return "collides from " + o.key + " = " + number_text(collides) + " (not at " + number_text(safe) + ")";
    case sweep::MarginKind::at_or_below_lo:
      return "already collides at lo = " + number_text(o.lo) + ": margin <= lo";
    case sweep::MarginKind::above_hi:
      return "no collision up to hi = " + number_text(o.hi) + ": margin > hi";
  }
  return "";
}

int margin_command(const MarginArgs& a) {
  Scenario base;
  try {
    base = load_scenario_file(a.file);
  } catch (const ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return kExitInvalidScenario;
  }
  const sweep::RunOne run = sweep::find_backend(a.backend);
  if (!run) {
    std::cerr << "swarm margin: --backend " << a.backend << ": not available yet: the " << a.backend
              << " backend is not built\n";
    return kExitUsage;
  }
  sweep::MarginOptions o;
  o.key = a.key;
  o.seeds = a.seeds;
  o.probes = a.probes;
  const std::optional<Range> def = default_range(a.key);
  if (!def && (!a.lo || !a.hi)) {
    std::cerr << "swarm margin: --vary " << a.key << ": give --lo and --hi (defaults exist only for delay and loss)\n";
    return kExitUsage;
  }
  o.lo = a.lo.value_or(def ? def->lo : 0.0);
  o.hi = a.hi.value_or(def ? def->hi : 0.0);
  o.tol = a.tol.value_or(def && !a.lo && !a.hi ? def->tol : (o.hi - o.lo) / 100.0);

  const std::atomic<bool>& g_stop = install_stop_signal();
  sweep::PoolOptions pool;
  pool.jobs = a.jobs > 0 ? a.jobs : usable_cores();
  pool.timeout_s = a.timeout_s;
  pool.stop = &g_stop;
  const sweep::RunBatch batch = [&](const std::vector<Scenario>& runs) {
    std::vector<sweep::RunResult> out(runs.size());
    if (!sweep::run_forked(runs, run, pool, [&](std::size_t i, const sweep::RunResult& r) { out[i] = r; }))
      throw Stopped{};
    return out;
  };
  sweep::MarginResult res;
  try {
    res = sweep::find_margin(base, o, batch);
  } catch (const Stopped&) {
    std::cerr << "swarm margin: interrupted\n";
    return kExitInterrupted;
  } catch (const sweep::SweepError& e) {
    std::cerr << "swarm margin: " << e.what() << "\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "swarm margin: " << e.what() << "\n";
    return kExitFailed;
  }
  std::cout << "margin of " << base.name << " in " << o.key << " over [" << sweep::number_text(o.lo) << ", "
            << sweep::number_text(o.hi) << "], tol " << sweep::number_text(o.tol) << ", " << o.probes
            << " probes, seeds " << base.seed << ".." << base.seed + std::uint64_t(o.seeds - 1) << "\n";
  for (const sweep::SeedMargin& m : res.per_seed)
    std::cout << "  seed " << std::setw(6) << std::left << m.seed << kind_text(m.kind, o, m.safe, m.collides) << "\n";
  std::cout << "any seed: " << kind_text(res.kind, o, res.safe, res.collides) << "; " << res.runs << " runs\n";
  for (const std::string& v : res.violations)
    std::cerr << "swarm margin: warning: not monotone in " << o.key << ": " << v << "\n";
  return 0;
}
}  // namespace

void add_margin_command(CLI::App& app) {
  auto a = std::make_shared<MarginArgs>();
  CLI::App* cmd = app.add_subcommand("margin", "Bisect for the smallest value of a key at which the scenario collides");
  cmd->add_option("file", a->file, "Scenario file (YAML)")->required();
  cmd->add_option("--vary", a->key, "The sweep key to vary: delay, loss, or any key of `swarm sweep`")->required();
  cmd->add_option("--lo", a->lo, "Lower end of the search interval (default for delay 0, loss 0)");
  cmd->add_option("--hi", a->hi, "Upper end (default for delay 1 s, loss 0.95)");
  cmd->add_option("--tol", a->tol, "Final bracket width (default delay 0.005 s, loss 0.01, else (hi - lo) / 100)");
  cmd->add_option("--seeds", a->seeds, "Seeds scenario seed + 0..N-1; collides = any seed collides")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--probe", a->probes, "Evenly spaced interior points evaluated before bisecting (default 3)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--jobs", a->jobs, "Runs at a time (default: the usable cores)")->check(CLI::Range(1, 1024));
  cmd->add_option("--timeout", a->timeout_s, "Per-run wall-clock limit [s] (0: none)")->check(node::seconds_in(0.0));
  cmd->add_option("--backend", a->backend, "inproc, or dds (once built)")->check(CLI::IsMember({"inproc", "dds"}));
  cmd->callback([a]() {
    const int rc = margin_command(*a);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace swarmsim::cli
