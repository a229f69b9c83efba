#pragma once
// Seeds and random variates for the link models: std::mt19937_64 (its output sequence is fixed
// by the C++ standard) with the transforms written here, so every standard library gives the
// same draws (the transcendental functions come from libm, which may differ in the last ulp).
#include <cstdint>
#include <random>

#include "swarmsim/core/types.hpp"

namespace swarmsim::netem {

// SplitMix64 finaliser (Steele, Lea, Flood 2014): a bijective 64-bit mix.
std::uint64_t splitmix64(std::uint64_t x);

// Seed of the directed link from -> to in a scenario; derive_seed(s, i, j) != derive_seed(s, j, i).
std::uint64_t derive_seed(std::uint64_t scenario_seed, DroneId from, DroneId to);

// Independent sub-stream `stream` of a link seed (one per decision kind, so sweeping one
// parameter leaves the draws of the others unchanged).
std::uint64_t stream_seed(std::uint64_t link_seed, std::uint64_t stream);

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  double uniform();        // [0, 1), 53 bits
  double uniform_open();   // (0, 1), 53 bits, never 0 or 1
  double normal();         // N(0, 1) by Box-Muller (cos branch only; two uniforms per draw)
  double exponential(double mean);  // inverse CDF: -mean ln U

 private:
  std::mt19937_64 engine_;
};

}  // namespace swarmsim::netem
