#include "swarmsim/agent/thrust_saturation.hpp"

#include <algorithm>
#include <cmath>

namespace swarmsim::agent {

SaturatedThrust saturate_thrust(const Vec3& T, const Vec3& T_dot, const LawSaturation& s) {
  SaturatedThrust r;
  r.T = T;
  r.T_dot = T_dot;
  double z = T.z(), z_dot = T_dot.z();
  if (z < s.f_min_N || z > s.f_max_N) {
    z = std::clamp(z, s.f_min_N, s.f_max_N);
    z_dot = 0.0;
    r.active = true;
  }
  const double tan_tilt = std::tan(s.tilt_max_rad);
  const double by_tilt = z * tan_tilt;
  const double by_total = std::sqrt(std::max(0.0, s.f_max_N * s.f_max_N - z * z));
  const double b = std::min(by_tilt, by_total);
  const double b_dot = by_tilt <= by_total ? z_dot * tan_tilt : (by_total > 0.0 ? -z * z_dot / by_total : 0.0);
  Eigen::Vector2d h(T.x(), T.y()), h_dot(T_dot.x(), T_dot.y());
  const double n_h = h.norm();
  if (n_h > b) {
    const Eigen::Vector2d n = h / n_h;
    h_dot = b_dot * n + b * (h_dot - n * n.dot(h_dot)) / n_h;
    h = b * n;
    r.active = true;
  }
  r.T = Vec3(h.x(), h.y(), z);
  r.T_dot = Vec3(h_dot.x(), h_dot.y(), z_dot);
  return r;
}

}  // namespace swarmsim::agent
