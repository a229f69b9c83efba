#pragma once
// Seeded test randomness: uniform doubles and uniform rotations, written here (std:: distributions
// are not portable across standard libraries).
#include <cmath>
#include <numbers>
#include <random>

#include "swarmsim/core/types.hpp"

namespace swarmsim::test {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : g_(seed) {}
  double uniform() { return static_cast<double>(g_() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  Vec3 vec(double a, double b) { return Vec3(uniform(a, b), uniform(a, b), uniform(a, b)); }
  // Uniform on the unit sphere (Archimedes: z uniform in [-1, 1], azimuth uniform).
  Vec3 unit() {
    const double z = uniform(-1.0, 1.0), phi = 2.0 * std::numbers::pi * uniform();
    const double r = std::sqrt(1.0 - z * z);
    return Vec3(r * std::cos(phi), r * std::sin(phi), z);
  }
  // Uniform on SO(3) (Shoemake's subgroup algorithm).
  Quat rotation() {
    const double u1 = uniform(), u2 = 2.0 * std::numbers::pi * uniform(), u3 = 2.0 * std::numbers::pi * uniform();
    const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
    return Quat(a * std::sin(u2), a * std::cos(u2), b * std::sin(u3), b * std::cos(u3)).normalized();
  }

 private:
  std::mt19937_64 g_;
};

}  // namespace swarmsim::test
