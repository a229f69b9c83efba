// `swarm run FILE`: run a scenario and write results/<run-id>/ (whole or not at all).
#include <csignal>
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "swarmsim/scenario/load.hpp"
#include "swarmsim/sim/inproc.hpp"
#include "swarmsim/sim/results.hpp"
#include "swarmsim/sim/results_dir.hpp"

namespace swarmsim::cli {

namespace {
std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop.store(true); }

struct RunArgs {
  std::string file;
  std::string backend = "inproc";
  std::string out;
  std::string results_root = "results";
  std::string feedforward;
  bool no_trajectories = false;
  bool fail_on_collision = false;
  bool quiet = false;
  std::int64_t seed = -1;
};

int run(const RunArgs& a) {
  Scenario s;
  try {
    s = load_scenario_file(a.file);
    if (a.seed >= 0) s.seed = static_cast<std::uint64_t>(a.seed);
    if (a.feedforward == "full") s.feedforward = Feedforward::full;
    if (a.feedforward == "agent") s.feedforward = Feedforward::agent;
    validate_scenario(s);
  } catch (const ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return kExitInvalidScenario;
  }
  const std::filesystem::path dir =
      a.out.empty() ? std::filesystem::path(a.results_root) / sim::make_run_id(s.name, a.backend)
                    : std::filesystem::path(a.out);
  if (std::filesystem::exists(dir)) {
    std::cerr << "swarm run: --out: '" << dir.string() << "' already exists (results are never overwritten)\n";
    return kExitUsage;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  sim::RunOutput out;
  try {
    sim::InprocOptions opt;
    opt.record_trajectories = !a.no_trajectories;
    opt.stop = &g_stop;
    out = sim::run_inproc(s, opt);
    out.metrics["results_dir"] = dir.string();
    sim::write_results(dir, s, out);
  } catch (const sim::Interrupted&) {
    std::cerr << "swarm run: interrupted; no results written\n";
    return kExitInterrupted;
  } catch (const std::exception& e) {
    std::cerr << "swarm run: " << e.what() << "\n";
    return kExitRunFailed;
  }
  if (!a.quiet) std::cout << sim::format_summary(out.metrics) << "results: " << dir.string() << "\n";
  if (a.fail_on_collision && !out.metrics["collisions"].empty()) return kExitCollision;
  return 0;
}
}  // namespace

void add_run_command(CLI::App& app) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand("run", "Run a scenario and write results/<run-id>/");
  cmd->add_option("file", a->file, "Scenario file (YAML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--backend", a->backend, "inproc (all in one process) or dds (processes over DDS)")
      ->check(CLI::IsMember({"inproc"}));
  cmd->add_option("--out", a->out, "Results directory (must not exist); default results/<run-id>");
  cmd->add_option("--results-root", a->results_root, "Parent of results/<run-id> when --out is not given");
  cmd->add_option("--feedforward", a->feedforward, "Override the scenario's feedforward: agent | full")
      ->check(CLI::IsMember({"agent", "full"}));
  cmd->add_option("--seed", a->seed, "Override the scenario's seed")->check(CLI::NonNegativeNumber);
  cmd->add_flag("--no-trajectories", a->no_trajectories, "Do not write trajectories.csv");
  cmd->add_flag("--fail-on-collision", a->fail_on_collision, "Exit 4 if any pair came closer than 2 r");
  cmd->add_flag("--quiet", a->quiet, "No summary on stdout");
  cmd->callback([a]() {
    const int rc = run(*a);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace swarmsim::cli
