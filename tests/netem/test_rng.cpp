// Seeds and base variates: derive_seed is asymmetric and collision-free on small id ranges;
// uniform, uniform_open and normal have the moments they claim (bounds: 4.5 sigma of the mean).
#include <catch2/catch.hpp>
#include <cmath>
#include <set>

#include "swarmsim/netem/rng.hpp"

using namespace swarmsim;
using namespace swarmsim::netem;

TEST_CASE("derive_seed distinguishes direction, pair and scenario seed", "[netem][rng]") {
  for (DroneId i = 0; i < 16; ++i)
    for (DroneId j = 0; j < 16; ++j)
      if (i != j) CHECK(derive_seed(7, i, j) != derive_seed(7, j, i));
  std::set<std::uint64_t> seen;
  for (std::uint64_t s = 0; s < 4; ++s)
    for (DroneId i = -2; i < 32; ++i)
      for (DroneId j = -2; j < 32; ++j) seen.insert(derive_seed(s, i, j));
  CHECK(seen.size() == 4u * 34u * 34u);  // no collisions among 4624 links
  CHECK(stream_seed(derive_seed(1, 1, 2), 0) != stream_seed(derive_seed(1, 1, 2), 1));
}

TEST_CASE("uniform, uniform_open and normal have the stated range and moments", "[netem][rng]") {
  Rng rng(12345);
  const int n = 200000;
  double sum_u = 0.0, sum_z = 0.0, sum_z2 = 0.0;
  bool in_range = true, open = true;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform();
    const double o = rng.uniform_open();
    in_range = in_range && u >= 0.0 && u < 1.0;
    open = open && o > 0.0 && o < 1.0;
    sum_u += u;
    const double z = rng.normal();
    sum_z += z;
    sum_z2 += z * z;
  }
  CHECK(in_range);
  CHECK(open);
  // Mean of U(0,1): sigma = sqrt(1/12 / n); of N(0,1): sqrt(1/n); of z^2 (chi2_1, var 2): sqrt(2/n).
  CHECK(std::abs(sum_u / n - 0.5) < 4.5 * std::sqrt(1.0 / 12.0 / n));
  CHECK(std::abs(sum_z / n) < 4.5 * std::sqrt(1.0 / n));
  CHECK(std::abs(sum_z2 / n - 1.0) < 4.5 * std::sqrt(2.0 / n));
}

TEST_CASE("exponential has the requested mean", "[netem][rng]") {
  Rng rng(99);
  const int n = 100000;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) sum += rng.exponential(0.25);
  CHECK(std::abs(sum / n - 0.25) < 4.5 * 0.25 / std::sqrt(double(n)));  // sd of Exp = mean
}
