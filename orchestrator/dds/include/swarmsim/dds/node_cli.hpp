#pragma once
// The command line shared by swarm-plant and swarm-agent: which run, which bus.
#include <CLI/CLI.hpp>

#include <atomic>
#include <string>

#include "swarmsim/bus/bus.hpp"
#include "swarmsim/dds/nodes.hpp"

namespace swarmsim::dds {

struct NodeArgs {
  std::string scenario_file;
  std::string vendor = "cyclone";
  int domain_id = -1;
  std::string partition;
  std::string run_id;
  std::string time_mode = "lockstep";
  std::string network = "loopback";
  std::string fast_transport = "udp";  // udp | udp-shm | tcp (Fast DDS only; docs/BUS.md)
  bool die_with_parent = false;
  std::string stats_dir;  // agent: write links-<id>.json (its incoming links' statistics) here at the end
  double discovery_timeout_s = 60.0;
  double tick_timeout_s = 10.0;
};

void add_node_options(CLI::App& app, NodeArgs& a);

// Loads the scenario, builds the participant and the node options; throws with a message naming
// the flag or file that is wrong.
struct NodeSetup {
  Scenario scenario;
  std::unique_ptr<bus::Participant> participant;
  NodeOptions options;
};
NodeSetup make_node_setup(const NodeArgs& a);

// SIGINT/SIGTERM set the flag (and nothing else); with --die-with-parent the process gets SIGTERM
// when its parent dies, so no node outlives its orchestrator.
const std::atomic<bool>& install_stop_signals(bool die_with_parent);

}  // namespace swarmsim::dds
