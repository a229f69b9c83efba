// `swarm check FILE...`: one line per valid file on stdout, each ScenarioError on stderr.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "scenario_arg.hpp"
#include "swarmsim/dds/launcher.hpp"
#include "swarmsim/scenario/load.hpp"
#include "swarmsim/scenario/setup.hpp"

namespace swarmsim::cli {

void add_check_command(CLI::App& app) {
  auto files = std::make_shared<std::vector<std::string>>();
  auto backend = std::make_shared<std::string>("inproc");
  auto sets = std::make_shared<std::vector<std::string>>();
  CLI::App* cmd = app.add_subcommand("check", "Validate scenario files without running them");
  cmd->add_option("FILE", *files, "Scenario files (YAML, docs/SCENARIO.md)")->required();
  cmd->add_option("--backend", *backend, "Also check what this backend needs: inproc | dds (drone limit, feedforward)")
      ->check(CLI::IsMember({"inproc", "dds"}));
  add_set_option(cmd, *sets);
  cmd->callback([files, backend, sets] {
    std::cout.precision(15);  // durations as written (27.995, 26.49), not rounded to 6 digits
    int worst = 0;  // 2 for an invalid file, 3 for a bad --set
    for (const std::string& file : *files) {
      Scenario s;
      if (const int rc = load_scenario_arg("check", file, *sets, s); rc != 0) {
        worst = std::max(worst, rc);
        continue;
      }
      try {
        if (*backend == "dds") {
          try {
            dds::validate_dds_scenario(s);
          } catch (const std::invalid_argument& e) {
            throw ScenarioError(file, 0, 0, "", std::string("--backend dds: ") + e.what());
          }
        }
        const auto flying = std::count_if(s.drones.begin(), s.drones.end(),
                                          [](const DroneSpec& d) { return d.kind == DroneKind::flying; });
        std::cout << "OK " << file << ": " << s.name << ", " << s.drones.size() << " drones (" << flying
                  << " flying), " << s.duration_s << " s";
        const double ran = tick_time(s, tick_count(s));
        if (std::abs(ran - s.duration_s) > 1e-9 * s.duration_s)
          std::cout << " (not a whole number of control ticks: runs " << ran << " s)";
        std::cout << "\n";
      } catch (const ScenarioError& e) {
        std::cerr << e.what() << "\n";
        worst = std::max(worst, int(kExitInvalidScenario));
      }
    }
    if (worst != 0) throw CLI::RuntimeError(worst);
  });
}

}  // namespace swarmsim::cli
