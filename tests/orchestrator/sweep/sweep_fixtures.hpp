#pragma once
// Scenarios for the sweep tests, built from the shipped thesis files (no working directory).
#include <string>

#include "swarmsim/netem/presets.hpp"
#include "swarmsim/scenario/load.hpp"

namespace swarmsim::sweep_test {

inline Scenario thesis(const std::string& stem) {
  return load_scenario_file(std::string(SWARMSIM_SOURCE_DIR) + "/scenarios/thesis/" + stem + ".yaml");
}

// The §4.3 crossing, shortened, under thesis-tcp links with one override per direction.
inline Scenario short_tcp_crossing(double duration_s) {
  Scenario s = thesis("crossing-k5-0.5");
  s.duration_s = duration_s;
  s.links.default_link = netem::preset("thesis-tcp");
  s.links.overrides[{1, 2}] = netem::preset("thesis-tcp");
  s.links.overrides[{2, 1}] = netem::preset("thesis-udp");
  return s;
}

}  // namespace swarmsim::sweep_test
