#pragma once
// Drives a Link the way the simulation does: per tick k, send(sample k at k tick), then read(k tick).
#include <cmath>
#include <cstdint>
#include <vector>

#include "swarmsim/netem/link.hpp"

namespace swarmsim::netem::test {

inline constexpr double kTick = 0.005;  // 200 Hz, the thesis's control rate

inline double t_of(std::int64_t k) { return double(k) * kTick; }
inline std::int64_t ns_of(double t_s) { return std::llround(t_s * 1e9); }

// A sample whose values identify its tick.
inline Sample sample_at(std::int64_t k, DroneId id = 2) {
  Sample s;
  s.value.id = id;
  s.value.p_e_F = Vec3(0.001 * double(k), -0.5 + 0.0002 * double(k), 0.25);
  s.value.v_e_F = Vec3(0.3, -0.1, 0.05 * std::sin(0.01 * double(k)));
  s.seq = k;
  s.t_send_s = t_of(k);
  return s;
}

inline ErrorState resting(DroneId id = 2) {
  ErrorState e;
  e.id = id;
  e.p_e_F = Vec3(-0.5, 0.0, -1.5);
  return e;
}

struct Trace {
  std::vector<SendResult> sends;
  std::vector<Reading> reads;
};

// n ticks of send-then-read, after preroll(resting()).
inline Trace run(Link& link, std::int64_t n, bool record_reads = true) {
  Trace tr;
  link.preroll(resting());
  tr.sends.reserve(std::size_t(n));
  if (record_reads) tr.reads.reserve(std::size_t(n));
  for (std::int64_t k = 0; k < n; ++k) {
    tr.sends.push_back(link.send(sample_at(k)));
    Reading r = link.read(t_of(k));
    if (record_reads) tr.reads.push_back(r);
  }
  return tr;
}

}  // namespace swarmsim::netem::test
