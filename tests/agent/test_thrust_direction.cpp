// (3.114)-(3.119): the tilt that takes e3 to a unit vector n, its body rate, and the rate's
// derivative, against geometry (Rodrigues) and central differences along a smooth n(t).
#include <catch2/catch.hpp>
#include <cmath>

#include "numdiff.hpp"
#include "sphere_path.hpp"
#include "swarmsim/agent/thrust_direction.hpp"
#include "swarmsim/core/so3.hpp"
#include "test_rng.hpp"

using namespace swarmsim;
using namespace swarmsim::agent;

SCENARIO("tilt_rotation (3.118) is the rotation that tilts e3 onto n", "[agent][tilt]") {
  GIVEN("1000 random unit vectors n with n3 > -0.99 (seeded)") {
    test::Rng rng(0xa9e7'0001);
    int tested = 0;
    while (tested < 1000) {
      const Vec3 n = rng.unit();
      if (n.z() <= -0.99) continue;
      ++tested;
      const Mat3 R = tilt_rotation(n);
      // Entries carry n_i n_j / (1 + n3) <= 2/0.01: roundoff ~ eps/(1 + n3) = 2e-14.
      CHECK(so3_defect(R) < 1e-12);
      CHECK((R * e3 - n).norm() < 1e-15);
      // Rodrigues (3.117) about the axis e3 x n by acos(n3): the minimal tilt, no yaw added.
      const Vec3 axis = e3.cross(n);
      if (axis.norm() > 1e-6) {
        const Mat3 R_rod = Eigen::AngleAxisd(std::acos(n.z()), axis.normalized()).toRotationMatrix();
        CHECK((R - R_rod).cwiseAbs().maxCoeff() < 1e-12);
      }
    }
  }
  GIVEN("n = e3") {
    THEN("R = I exactly") { CHECK(tilt_rotation(e3) == Mat3::Identity()); }
  }
}

SCENARIO("tilt_rate (3.119) and tilt_rate_dot along a smooth n(t)", "[agent][tilt]") {
  test::Rng rng(0xa9e7'0002);
  for (int trial = 0; trial < 20; ++trial) {
    const test::SpherePath path = test::random_path(rng);
    GIVEN("random path " << trial) {
      auto R_of = [&](double t) { return tilt_rotation(path.n(t)); };
      auto w_of = [&](double t) { return tilt_rate(path.n(t), path.n_dot(t)); };
      for (double t = 0.1; t < 0.95; t += 0.2) {
        const Vec3 n = path.n(t), nd = path.n_dot(t), ndd = path.n_ddot(t);
        REQUIRE(n.z() > -0.87);
        // The test's own rates first: n' and n'' against differences of n(t). With rates <= 6 rad/s,
        // |x^(k)| <= 6^k: d1 at h = 1e-3 errs h^4 6^5/30 + eps/h < 3e-10, d2 at h = 2e-3 errs
        // h^4 6^6/90 + 3 eps/h^2 < 1e-8; the same bounds hold for R(t) and w(t) below.
        REQUIRE((test::d1([&](double s) { return path.n(s); }, t, 1e-3) - nd).norm() < 1e-9);
        REQUIRE((test::d2([&](double s) { return path.n(s); }, t, 2e-3) - ndd).norm() < 1e-7);
        const Mat3 R = R_of(t);
        const Mat3 R_dot = test::d1(R_of, t, 1e-3);
        const Vec3 w = tilt_rate(n, nd);
        THEN("R' = R S(w) at t = " << t) {
          CHECK((R_dot - R * skew(w)).cwiseAbs().maxCoeff() < 1e-9);
          CHECK((vee(R.transpose() * R_dot) - w).norm() < 1e-9);
        }
        THEN("tilt_rate_dot = d/dt tilt_rate at t = " << t) {
          const Vec3 w_dot_num = test::d1(w_of, t, 1e-3);
          CHECK((tilt_rate_dot(n, nd, ndd) - w_dot_num).norm() < 1e-8 * (1.0 + w_dot_num.norm()));
        }
      }
    }
  }
}

SCENARIO("normalise_with_rates gives n = T/|T| and its first two derivatives", "[agent][tilt]") {
  test::Rng rng(0xa9e7'0003);
  for (int trial = 0; trial < 20; ++trial) {
    // T(t) = c0 + c1 t + c2 t^2 + c3 t^3, |c0| ~ 1 so |T| stays away from 0 on [0, 1].
    Vec3 c[4] = {rng.unit() * rng.uniform(0.8, 2.0), rng.vec(-0.3, 0.3), rng.vec(-0.3, 0.3), rng.vec(-0.1, 0.1)};
    auto T = [&](double t) -> Vec3 { return c[0] + t * (c[1] + t * (c[2] + t * c[3])); };
    auto T_dot = [&](double t) -> Vec3 { return c[1] + t * (2.0 * c[2] + 3.0 * t * c[3]); };
    auto T_ddot = [&](double t) -> Vec3 { return 2.0 * c[2] + 6.0 * t * c[3]; };
    GIVEN("random cubic T(t), trial " << trial) {
      for (double t = 0.1; t < 0.95; t += 0.2) {
        const UnitVectorRates r = normalise_with_rates(T(t), T_dot(t), T_ddot(t));
        auto n_of = [&](double s) -> Vec3 { return T(s).normalized(); };
        auto norm_of = [&](double s) { return T(s).norm(); };
        THEN("against differences of T(t)/|T(t)| and |T(t)| at t = " << t) {
          CHECK((r.n - T(t).normalized()).norm() < 1e-15);
          CHECK(r.norm == Approx(T(t).norm()).epsilon(1e-15));
          // |T'|/|T| < 1: d1 at h = 1e-3 errs < 1e-12 + eps/h; d2 at h = 1e-2 errs h^4/90 + 3 eps/h^2 < 1e-10.
          CHECK((r.n_dot - test::d1(n_of, t, 1e-3)).norm() < 1e-9);
          CHECK(r.norm_dot == Approx(test::d1(norm_of, t, 1e-3)).margin(1e-9));
          CHECK((r.n_ddot - test::d2(n_of, t, 1e-2)).norm() < 1e-7);
        }
      }
    }
  }
}
