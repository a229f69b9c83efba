#pragma once
// SO(3) helpers used by the law and the plant.
#include <cmath>

#include "swarmsim/core/types.hpp"

namespace swarmsim {

// S(a) b = a x b (3.77; the thesis's "in SO(3)" means so(3)).
inline Mat3 skew(const Vec3& a) {
  Mat3 S;
  S << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return S;
}

// Inverse of skew for a skew-symmetric matrix (the antisymmetric part is used).
inline Vec3 vee(const Mat3& S) {
  return 0.5 * Vec3(S(2, 1) - S(1, 2), S(0, 2) - S(2, 0), S(1, 0) - S(0, 1));
}

// Rotation exp(S(phi)) by Rodrigues' formula.
inline Mat3 exp_so3(const Vec3& phi) {
  const double th = phi.norm();
  const Mat3 K = skew(phi);
  if (th < 1e-9) return Mat3::Identity() + K + 0.5 * K * K;
  return Mat3::Identity() + std::sin(th) / th * K + (1.0 - std::cos(th)) / (th * th) * K * K;
}

// Distance of R from SO(3): max(|R^T R - I|, |det R - 1|).
inline double so3_defect(const Mat3& R) {
  return std::max((R.transpose() * R - Mat3::Identity()).cwiseAbs().maxCoeff(),
                  std::abs(R.determinant() - 1.0));
}

inline bool all_finite(const Vec3& a) { return a.allFinite(); }

}  // namespace swarmsim
