#include "swarmsim/netem/delay.hpp"

#include <cmath>

namespace swarmsim::netem {

double draw_delay(double delay_s, const JitterConfig& j, Rng& rng) {
  switch (j.dist) {
    case JitterDist::none:
      return delay_s;
    case JitterDist::uniform:
      return delay_s + j.a_s + (j.b_s - j.a_s) * rng.uniform();
    case JitterDist::normal: {
      if (j.sigma_s == 0.0) return delay_s;
      for (;;) {
        const double x = j.sigma_s * rng.normal();
        if (delay_s + x >= 0.0) return delay_s + x;
      }
    }
    case JitterDist::lognormal:
      return delay_s + std::exp(j.mu_log + j.sigma_log * rng.normal());
    case JitterDist::pareto:
      // Inverse of F(x) = 1 - (scale / x)^shape with 1 - F = U in (0, 1).
      return delay_s + j.scale_s * std::pow(rng.uniform_open(), -1.0 / j.shape);
  }
  return delay_s;
}

}  // namespace swarmsim::netem
