// swarm-plant: integrates every flying drone of a run and owns its sim time (dds backend).
#include "swarmsim/node/node_cli.hpp"
#include "swarmsim/plant/plant_node.hpp"

int main(int argc, char** argv) {
  CLI::App app{"swarm-plant: the dynamics of every drone of a swarmsim run, on DDS"};
  swarmsim::node::NodeArgs a;
  swarmsim::node::add_node_options(app, a, false);
  return swarmsim::node::node_main(argc, argv, app, a, "swarm-plant", [](swarmsim::node::NodeSetup& st, const std::atomic<bool>& stop) {
    return swarmsim::plant::run_plant_node(st.scenario, *st.participant, st.options, stop);
  });
}
