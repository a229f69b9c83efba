// swarm-plant: integrates every flying drone of a run and owns its sim time (dds backend).
#include <iostream>

#include "swarmsim/dds/node_cli.hpp"
#include "swarmsim/scenario/yaml_reader.hpp"

int main(int argc, char** argv) {
  CLI::App app{"swarm-plant: the dynamics of every drone of a swarmsim run, on DDS"};
  swarmsim::dds::NodeArgs a;
  swarmsim::dds::add_node_options(app, a);
  if (const int rc = swarmsim::dds::parse_node_command_line(app, argc, argv, "swarm-plant"); rc >= 0) return rc;
  const auto& stop = swarmsim::dds::install_stop_signals(a.die_with_parent);
  try {
    auto st = swarmsim::dds::make_node_setup(a, "plant");
    return swarmsim::dds::run_plant_node(st.scenario, *st.participant, st.options, stop);
  } catch (const swarmsim::ScenarioError& e) {
    std::cerr << "swarm-plant: " << e.what() << "\n";
    return swarmsim::dds::kNodeInvalidScenario;
  } catch (const std::exception& e) {
    std::cerr << "swarm-plant: " << e.what() << "\n";
    return swarmsim::dds::kNodeFailed;
  }
}
