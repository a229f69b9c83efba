#pragma once
// Shortest round-trip decimal text of a double (std::to_chars), appended without allocating:
// the one number writer of the results files written per tick (trajectories.csv, link_record.csv).

#include <charconv>
#include <string>

namespace swarmsim::sim {

inline void append_number(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

}  // namespace swarmsim::sim
