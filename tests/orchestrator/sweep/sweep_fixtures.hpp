#pragma once
// Scenarios for the sweep tests, built from the shipped thesis files (no working directory).
#include <string>

#include "swarmsim/netem/presets.hpp"
#include "swarmsim/scenario/load.hpp"
#include "swarmsim/sweep/margin.hpp"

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

// A margin over the default link's constant delay [s] from lo to hi, to tol, over `seeds` seeds.
inline sweep::MarginOptions delay_options(double lo, double hi, double tol, int seeds) {
  sweep::MarginOptions o;
  o.key = "delay";
  o.lo = lo;
  o.hi = hi;
  o.tol = tol;
  o.seeds = seeds;
  return o;
}

}  // namespace swarmsim::sweep_test
