#pragma once
// Fast DDS's shared-memory transport files in /dev/shm that a killed process left behind. Fast DDS 2.x
// keeps, per segment fastrtps_<16 hex> and per port fastrtps_port<N>, lock files (<name>_el, <name>_sl)
// that a live user holds with flock(); a file whose every lock can be taken exclusively has no user.
#include <chrono>
#include <cstddef>
#include <filesystem>

namespace swarmsim::bus::detail::fast {

// Removes this user's unused segments and ports (with their lock files and a port's sem.<name>_mutex)
// whose lock files are older than min_age (a file being created has not been locked yet). Returns how
// many segments and ports were removed.
std::size_t remove_unused_shm(const std::filesystem::path& dir = "/dev/shm",
                              std::chrono::seconds min_age = std::chrono::seconds(10));

}  // namespace swarmsim::bus::detail::fast
