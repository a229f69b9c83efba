#pragma once
// Seeded randomness of the fault tests, with its own integer distributions (std:: distributions
// differ between standard libraries; no std::random_device anywhere).
#include <cstdint>
#include <vector>

namespace swarmsim::faults {

// PCG32 (O'Neill, pcg-random.org: XSH RR output of a 64-bit LCG).
class Pcg32 {
 public:
  explicit Pcg32(std::uint64_t seed, std::uint64_t stream = 54) : inc_((stream << 1u) | 1u) {
    next();
    state_ += seed;
    next();
  }
  std::uint32_t next() {
    const std::uint64_t old = state_;
    state_ = old * 6364136223846793005ULL + inc_;
    const auto xorshifted = static_cast<std::uint32_t>(((old >> 18u) ^ old) >> 27u);
    const auto rot = static_cast<std::uint32_t>(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((32u - rot) & 31u));
  }
  // Uniform in [0, n) by rejection (no modulo bias); n > 0.
  std::uint32_t below(std::uint32_t n) {
    const std::uint32_t threshold = (0u - n) % n;
    for (;;)
      if (const std::uint32_t r = next(); r >= threshold) return r % n;
  }
  double uniform() { return double(next()) * 0x1.0p-32; }  // [0, 1)
  bool chance(std::uint32_t percent) { return below(100) < percent; }
  template <typename T>
  const T& pick(const std::vector<T>& v) { return v[below(static_cast<std::uint32_t>(v.size()))]; }

 private:
  std::uint64_t state_ = 0;
  std::uint64_t inc_;
};

}  // namespace swarmsim::faults
