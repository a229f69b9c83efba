// swarmsim-test-collector: the orchestrator's collector alone, as a process with the node command
// line (so it can take --network system), writing the results directory like `swarm run`. The
// netns test runs it where `swarm run` cannot yet: its launcher always uses the loopback network.
#include <iostream>

#include "swarmsim/dds/node_cli.hpp"
#include "swarmsim/sim/results.hpp"

int main(int argc, char** argv) {
  CLI::App app{"swarmsim-test-collector: gathers a dds run from the bus and writes its results"};
  swarmsim::dds::NodeArgs a;
  std::string out;
  swarmsim::dds::add_node_options(app, a);
  app.add_option("--out", out, "Results directory (must not exist)")->required();
  CLI11_PARSE(app, argc, argv);
  const auto& stop = swarmsim::dds::install_stop_signals(a.die_with_parent);
  try {
    auto st = swarmsim::dds::make_node_setup(a);
    swarmsim::dds::CollectorOptions co;
    co.node = st.options;
    co.log = [](const std::string& line) { std::cerr << "collector: " << line << "\n"; };
    const swarmsim::sim::RunOutput result = swarmsim::dds::run_collector(st.scenario, *st.participant, co, stop);
    swarmsim::sim::write_results(out, st.scenario, result);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "collector: " << e.what() << "\n";
    return 1;
  }
}
