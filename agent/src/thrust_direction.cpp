#include "swarmsim/agent/thrust_direction.hpp"

namespace swarmsim::agent {

UnitVectorRates normalise_with_rates(const Vec3& T, const Vec3& T_dot, const Vec3& T_ddot) {
  UnitVectorRates r;
  r.norm = T.norm();
  r.n = T / r.norm;
  r.norm_dot = r.n.dot(T_dot);
  r.n_dot = (T_dot - r.n * r.norm_dot) / r.norm;
  const double norm_ddot = r.n_dot.dot(T_dot) + r.n.dot(T_ddot);
  r.n_ddot = (T_ddot - r.n_dot * r.norm_dot - r.n * norm_ddot - r.n_dot * r.norm_dot) / r.norm;
  return r;
}

Mat3 tilt_rotation(const Vec3& n) {
  const double s = 1.0 + n.z();
  Mat3 R;  // (3.118)
  R << 1.0 - n.x() * n.x() / s, -n.x() * n.y() / s, n.x(),
      -n.x() * n.y() / s, 1.0 - n.y() * n.y() / s, n.y(),
      -n.x(), -n.y(), n.z();
  return R;
}

Vec3 tilt_rate(const Vec3& n, const Vec3& nd) {
  const double s = 1.0 + n.z();  // (3.119)
  return Vec3(-nd.y() + n.y() * nd.z() / s, nd.x() - n.x() * nd.z() / s,
              (n.y() * nd.x() - n.x() * nd.y()) / s);
}

Vec3 tilt_rate_dot(const Vec3& n, const Vec3& nd, const Vec3& ndd) {
  const double s = 1.0 + n.z();
  const double s2 = s * s;
  const double w3 = (n.y() * nd.x() - n.x() * nd.y()) / s;
  return Vec3(-ndd.y() + (nd.y() * nd.z() + n.y() * ndd.z()) / s - n.y() * nd.z() * nd.z() / s2,
              ndd.x() - (nd.x() * nd.z() + n.x() * ndd.z()) / s + n.x() * nd.z() * nd.z() / s2,
              (n.y() * ndd.x() - n.x() * ndd.y()) / s - w3 * nd.z() / s);
}

}  // namespace swarmsim::agent
