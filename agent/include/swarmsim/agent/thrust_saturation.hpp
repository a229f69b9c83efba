#pragma once
// Saturation in the law (§5.2, first recommendation; docs/MODELS.md): the desired thrust vector
// T = f_r e3 + m R_r^T R_f u_e of (3.110)/(3.112), in B_r, bounded so that the total thrust stays in
// [f_min, f_max] and the tilt of f_d = T / |T| from e3 stays at most tilt_max < pi/2: then
// f_3d >= cos(tilt_max) > 0 and R_d (3.118), w_d (3.119) are always defined.
// Vertical first: T_z is clamped to [f_min, f_max]; the horizontal part is then scaled down to at most
// b = min(T_z tan(tilt_max), sqrt(f_max^2 - T_z^2)). T' is differentiated piecewise (a clamped
// component's rate is 0), which is the derivative wherever the bound is not switching.
#include "swarmsim/core/law_options.hpp"
#include "swarmsim/core/types.hpp"

namespace swarmsim::agent {

struct SaturatedThrust {
  Vec3 T = Vec3::Zero();      // bounded thrust vector [N], B_r
  Vec3 T_dot = Vec3::Zero();  // its rate [N/s]
  bool active = false;        // a bound was applied
};

SaturatedThrust saturate_thrust(const Vec3& T, const Vec3& T_dot, const LawSaturation& s);

}  // namespace swarmsim::agent
