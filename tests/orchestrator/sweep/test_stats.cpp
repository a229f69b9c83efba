// Wilson score interval and median against hand-computed values.
#include <catch2/catch.hpp>

#include <cmath>

#include "swarmsim/sweep/stats.hpp"

using namespace swarmsim::sweep;

TEST_CASE("Wilson 95 % interval", "[sweep]") {
  SECTION("3 of 10: p = 0.3; by hand with z = 1.96: centre 0.49208 / 1.38416, half 1.416021 sqrt(0.030604)") {
    const Interval w = wilson_interval(3, 10, 1.96);
    CHECK(w.lo == Approx(0.107789).margin(2e-6));
    CHECK(w.hi == Approx(0.603226).margin(2e-6));
  }
  SECTION("0 of n: lo = 0, hi = z^2 / (n + z^2)") {
    const double z = 1.959963984540054;
    const Interval w = wilson_interval(0, 20);
    CHECK(w.lo == 0.0);
    CHECK(w.hi == Approx(z * z / (20 + z * z)).epsilon(1e-12));
  }
  SECTION("n of n mirrors 0 of n") {
    const Interval a = wilson_interval(0, 7), b = wilson_interval(7, 7);
    CHECK(b.lo == Approx(1.0 - a.hi).epsilon(1e-12));
    CHECK(b.hi == 1.0);
  }
  SECTION("the interval holds p and shrinks like 1 / sqrt(n)") {
    const Interval w100 = wilson_interval(50, 100), w10000 = wilson_interval(5000, 10000);
    CHECK((w100.lo < 0.5 && 0.5 < w100.hi));
    CHECK((w100.hi - w100.lo) / (w10000.hi - w10000.lo) == Approx(10.0).epsilon(0.02));
  }
  CHECK_THROWS(wilson_interval(1, 0));
  CHECK_THROWS(wilson_interval(4, 3));
}

TEST_CASE("median", "[sweep]") {
  CHECK(median({3.0}) == 3.0);
  CHECK(median({5.0, 1.0, 3.0}) == 3.0);
  CHECK(median({4.0, 1.0, 3.0, 2.0}) == 2.5);
  CHECK_THROWS(median({}));
}
