#pragma once
// SIGINT/SIGTERM for the `swarm` subcommands: the handler only sets a flag the loops watch.
#include <atomic>

namespace swarmsim::cli {

// Installs the handlers (idempotent) and returns the flag they set.
const std::atomic<bool>& install_stop_signal();

}  // namespace swarmsim::cli
