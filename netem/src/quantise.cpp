#include "swarmsim/netem/quantise.hpp"

#include <algorithm>
#include <cmath>

namespace swarmsim::netem {

double quantise(double x, double lsb) {
  const double counts = std::clamp(std::round(x / lsb), -kInt16Max, kInt16Max);
  return counts * lsb;
}

ErrorState quantise(const ErrorState& e, const QuantConfig& q) {
  ErrorState out = e;
  if (q.p_lsb_m > 0.0)
    for (int k = 0; k < 3; ++k) out.p_e_F[k] = quantise(e.p_e_F[k], q.p_lsb_m);
  if (q.v_lsb_mps > 0.0)
    for (int k = 0; k < 3; ++k) out.v_e_F[k] = quantise(e.v_e_F[k], q.v_lsb_mps);
  return out;
}

}  // namespace swarmsim::netem
