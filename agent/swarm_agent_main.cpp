// swarm-agent --id N: one drone's controller (dds backend). Can be started by hand on another
// host against `swarm run --backend dds --attach` (same scenario file, domain and partition).
#include <iostream>

#include "swarmsim/dds/node_cli.hpp"

int main(int argc, char** argv) {
  CLI::App app{"swarm-agent: one drone's controller of a swarmsim run, on DDS"};
  swarmsim::dds::NodeArgs a;
  int id = -1;
  app.add_option("--id", id, "Drone id (from the scenario)")->required();
  swarmsim::dds::add_node_options(app, a);
  CLI11_PARSE(app, argc, argv);
  const auto& stop = swarmsim::dds::install_stop_signals(a.die_with_parent);
  try {
    auto st = swarmsim::dds::make_node_setup(a);
    return swarmsim::dds::run_agent_node(st.scenario, id, *st.participant, st.options, stop);
  } catch (const std::exception& e) {
    std::cerr << "swarm-agent " << id << ": " << e.what() << "\n";
    return swarmsim::dds::kNodeFailed;
  }
}
