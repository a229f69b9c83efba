#include "stop_signal.hpp"

#include <csignal>

namespace swarmsim::cli {

namespace {
std::atomic<bool> g_stop{false};
extern "C" void swarm_cli_on_stop_signal(int) { g_stop.store(true); }
}  // namespace

const std::atomic<bool>& install_stop_signal() {
  std::signal(SIGINT, swarm_cli_on_stop_signal);
  std::signal(SIGTERM, swarm_cli_on_stop_signal);
  return g_stop;
}

}  // namespace swarmsim::cli
