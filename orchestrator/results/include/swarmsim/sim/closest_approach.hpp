#pragma once
// The closest approach of a pair within one control tick, from the relative state at both ends:
// r = rho_i - rho_j [m], w = v_i - v_j [m/s] (any frame), s in [0, h] the time into the tick [s].
#include "swarmsim/core/types.hpp"

namespace swarmsim::sim {

struct Approach {
  double d;  // smallest |r(s)| over [0, h] [m] (or a lower bound of it)
  double s;  // where [s]
};

// Single integrator (3.1), input held: r(s) = r0 + (r1 - r0) s / h. Exact.
Approach closest_approach_linear(const Vec3& r0, const Vec3& r1, double h);

// Double integrator (3.58), input held: constant relative acceleration a = (w1 - w0) / h, so
// r(s) = r0 + w0 s + a s^2 / 2 and the minimum of the quartic |r(s)|^2 is at 0, h or a root of the
// cubic r . r' in between. Exact to rounding.
Approach closest_approach_constant_acceleration(const Vec3& r0, const Vec3& w0, const Vec3& w1, double h);

// Any motion with |r''| <= a_max over the tick: |r(s) - (r0 + w0 s)| <= a_max s^2 / 2 from the start,
// the same from the end, each used over its half: a lower bound of the smallest |r(s)| (>= 0), s where
// the linear part comes closest. Equals closest_approach_linear of the half-ticks when a_max = 0.
Approach closest_approach_bound(const Vec3& r0, const Vec3& w0, const Vec3& r1, const Vec3& w1, double h, double a_max);

}  // namespace swarmsim::sim
