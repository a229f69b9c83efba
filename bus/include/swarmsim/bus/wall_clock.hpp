#pragma once
// The wall clock of the *_wall_ns message fields: std::chrono::system_clock, ns since the Unix epoch.
#include <chrono>
#include <cstdint>

namespace swarmsim::bus {

inline std::int64_t wall_clock_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace swarmsim::bus
