// swarm-agent --id N: one drone's controller (dds backend). Can be started by hand on another
// host against `swarm run --backend dds --attach` (same scenario file, domain and partition).
#include <cstdio>
#include <fstream>
#include <iostream>

#include "swarmsim/dds/node_cli.hpp"
#include "swarmsim/scenario/yaml_reader.hpp"

int main(int argc, char** argv) {
  CLI::App app{"swarm-agent: one drone's controller of a swarmsim run, on DDS"};
  swarmsim::dds::NodeArgs a;
  int id = -1;
  app.add_option("--id", id, "Drone id (from the scenario)")->required();
  std::int64_t stall_at = -1;
  app.add_option("--fault-stall-at-tick", stall_at,
                 "Fault drill: at this tick the control loop stops for good while DDS runs on (docs/FAULTS.md)")
      ->check(CLI::NonNegativeNumber);
  swarmsim::dds::add_node_options(app, a);
  if (const int rc = swarmsim::dds::parse_node_command_line(app, argc, argv, "swarm-agent"); rc >= 0) return rc;
  a.agent_id = id;
  const auto& stop = swarmsim::dds::install_stop_signals(a.die_with_parent);
  try {
    auto st = swarmsim::dds::make_node_setup(a, "agent-" + std::to_string(id));
    st.options.fault_stall_at_tick = stall_at;
    nlohmann::json links;
    const int rc = swarmsim::dds::run_agent_node(st.scenario, id, *st.participant, st.options, stop, &links);
    if (!a.stats_dir.empty()) {
      const std::string path = a.stats_dir + "/links-" + std::to_string(id) + ".json";
      std::ofstream f(path + ".tmp");
      f << links.dump() << "\n";
      f.close();
      if (!f || std::rename((path + ".tmp").c_str(), path.c_str()) != 0) {
        std::cerr << "swarm-agent " << id << ": cannot write " << path << "\n";
        return swarmsim::dds::kNodeFailed;
      }
    }
    return rc;
  } catch (const swarmsim::ScenarioError& e) {
    std::cerr << "swarm-agent " << id << ": " << e.what() << "\n";
    return swarmsim::dds::kNodeInvalidScenario;
  } catch (const swarmsim::dds::NodeUsageError& e) {
    std::cerr << "swarm-agent " << id << ": " << e.what() << "\n";
    return swarmsim::dds::kNodeUsage;
  } catch (const std::exception& e) {
    std::cerr << "swarm-agent " << id << ": " << e.what() << "\n";
    return swarmsim::dds::kNodeFailed;
  }
}
