#pragma once
// int16 transmission of the error state (thesis 4.2.3: "the sent signal is of the int16 data type").
#include "swarmsim/core/types.hpp"
#include "swarmsim/netem/link_config.hpp"

namespace swarmsim::netem {

inline constexpr double kInt16Max = 32767.0;  // symmetric range: -32768 is never produced

// lsb * round(x / lsb) saturated to +-32767 lsb (round half away from zero); lsb > 0, x finite.
double quantise(double x, double lsb);

// p_e with q.p_lsb_m, v_e with q.v_lsb_mps; a zero lsb leaves that vector untouched (same bits).
ErrorState quantise(const ErrorState& e, const QuantConfig& q);

}  // namespace swarmsim::netem
