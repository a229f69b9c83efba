// int16 quantisation: error at most half a step inside the range, saturation at +-32767 steps.
#include <catch2/catch.hpp>
#include <cmath>

#include "harness.hpp"
#include "swarmsim/netem/quantise.hpp"

using namespace swarmsim;
using namespace swarmsim::netem;
using namespace swarmsim::netem::test;

TEST_CASE("quantise: within half a step, on the grid, saturating", "[netem][quantise]") {
  const double lsb = 0.001;
  for (double x = -32.8; x <= 32.8; x += 0.000137) {
    const double q = quantise(x, lsb);
    const double counts = q / lsb;
    // On the grid: q / lsb is an integer up to the rounding of one product and one division.
    REQUIRE(std::abs(counts - std::round(counts)) < 1e-9);
    REQUIRE(std::abs(std::round(counts)) <= 32767.0);
    if (std::abs(x) <= 32767.0 * lsb) {
      // |x - q| <= lsb / 2, plus the rounding of x / lsb and counts * lsb (a few ulp of |x|).
      REQUIRE(std::abs(x - q) <= 0.5 * lsb + 8.0 * std::numeric_limits<double>::epsilon() * std::abs(x));
    } else {
      REQUIRE(q == std::copysign(32767.0 * lsb, x));
    }
  }
  CHECK(quantise(1e9, lsb) == 32767.0 * lsb);
  CHECK(quantise(-1e9, lsb) == -32767.0 * lsb);
  // Exact halves (binary fractions) round away from zero.
  CHECK(quantise(0.375, 0.25) == 0.5);
  CHECK(quantise(-0.375, 0.25) == -0.5);
}

TEST_CASE("a link with quantisation delivers quantised p_e and v_e with their own steps", "[netem][quantise]") {
  LinkConfig c;
  c.quant = {0.001, 0.01};
  Link link(c, 1, kTick);
  link.preroll(resting());
  Sample s = sample_at(0);
  s.value.p_e_F = Vec3(0.12345, -40.0, 0.0004);
  s.value.v_e_F = Vec3(0.126, 400.0, -0.004);
  link.send(s);
  const Reading r = link.read(0.0);
  CHECK(r.value.p_e_F.x() == Approx(0.123).margin(1e-12));
  CHECK(r.value.p_e_F.y() == Approx(-32.767).margin(1e-12));  // saturated
  CHECK(r.value.p_e_F.z() == 0.0);
  CHECK(r.value.v_e_F.x() == Approx(0.13).margin(1e-12));
  CHECK(r.value.v_e_F.y() == Approx(327.67).margin(1e-9));
  CHECK(r.value.v_e_F.z() == Approx(0.0).margin(1e-15));
}
