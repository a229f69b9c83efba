#pragma once
// One draw of a sample's delay: the constant part plus a jitter draw (inverse CDF / Box-Muller).
#include "swarmsim/netem/link_config.hpp"
#include "swarmsim/netem/rng.hpp"

namespace swarmsim::netem {

// delay_s + jitter [s], >= 0 for a valid config. normal: redrawn until delay_s + x >= 0, i.e.
// N(0, sigma^2) truncated to x >= -delay_s (at most half the draws are redrawn).
double draw_delay(double delay_s, const JitterConfig& jitter, Rng& rng);

}  // namespace swarmsim::netem
