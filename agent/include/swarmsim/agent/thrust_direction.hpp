#pragma once
// The attitude that tilts e3 onto a unit thrust direction n (3.114)-(3.118), and its body rates (3.119).
#include "swarmsim/core/types.hpp"

namespace swarmsim::agent {

// Unit vector n = T/|T| and its first two time derivatives, from T, T', T''.
struct UnitVectorRates {
  Vec3 n, n_dot, n_ddot;
  double norm;      // |T|
  double norm_dot;  // d|T|/dt
};
UnitVectorRates normalise_with_rates(const Vec3& T, const Vec3& T_dot, const Vec3& T_ddot);

// (3.118): R with R e3 = n; singular at n3 = -1 (callers check n3 > -1 first).
Mat3 tilt_rotation(const Vec3& n);

// (3.119): w with R' = R S(w) for R = tilt_rotation(n(t)).
Vec3 tilt_rate(const Vec3& n, const Vec3& n_dot);

// Time derivative of (3.119) (our differentiation of it; checked numerically in the tests).
Vec3 tilt_rate_dot(const Vec3& n, const Vec3& n_dot, const Vec3& n_ddot);

}  // namespace swarmsim::agent
