#include "swarmsim/netem/rng.hpp"

#include <cmath>
#include <numbers>

namespace swarmsim::netem {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

std::uint64_t derive_seed(std::uint64_t scenario_seed, DroneId from, DroneId to) {
  // (from, to) packed as an ordered pair, so swapping them gives another input to the mix.
  const std::uint64_t pair = (std::uint64_t(std::uint32_t(from)) << 32) | std::uint32_t(to);
  return splitmix64(splitmix64(scenario_seed) ^ splitmix64(pair ^ 0x6C696E6B00000000ULL));
}

std::uint64_t stream_seed(std::uint64_t link_seed, std::uint64_t stream) {
  return splitmix64(link_seed ^ splitmix64(stream + 1));
}

double Rng::uniform() { return double(engine_() >> 11) * 0x1.0p-53; }

double Rng::uniform_open() { return (double(engine_() >> 11) + 0.5) * 0x1.0p-53; }

double Rng::normal() {
  const double u1 = uniform_open();
  const double u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

double Rng::exponential(double mean) { return -mean * std::log(uniform_open()); }

}  // namespace swarmsim::netem
