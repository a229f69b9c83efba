// The formation frame and one agent's reference (3.78)-(3.79) against differences of rho_r(t), R_r(t).
#include <catch2/catch.hpp>
#include <cmath>

#include "numdiff.hpp"
#include "swarmsim/agent/reference.hpp"
#include "swarmsim/core/so3.hpp"
#include "test_rng.hpp"

using namespace swarmsim;
using namespace swarmsim::agent;

SCENARIO("reference_at with a rotating formation is a feasible trajectory of (3.76)", "[agent][reference]") {
  test::Rng rng(0x4ef0'0001);
  const double m = BodyParams{}.mass_kg;
  for (int trial = 0; trial < 10; ++trial) {
    Formation F;
    F.rho_f_W = rng.vec(-2.0, 2.0);
    F.R_f0 = rng.rotation().toRotationMatrix();
    F.omega_f_F = rng.unit() * rng.uniform(0.3, 1.5);  // |w_f|^2 |p_r| <= 3.4 < g: thrust points up
    const Vec3 p_r = rng.unit() * rng.uniform(0.3, 1.5);
    GIVEN("random formation " << trial << ", |w_f| = " << F.omega_f_F.norm()) {
      auto ref = [&](double t) { return reference_at(F, p_r, m, t); };
      for (const double t : {0.0, 0.7, 2.3}) {
        const Reference r = ref(t);
        // rho_r^(k) = R_f S(w_f)^k p_r, so |rho_r^(k)| <= |p_r| |w_f|^k exactly: d1 (h = 1e-3) errs
        // < h^4 |p_r| |w_f|^5/30 + eps |rho_r|/h < 1e-11; d2 (h = 1e-2) errs h^4 |p_r| |w_f|^6/90 plus
        // roundoff 3 eps |rho_r|/h^2 (< 1e-11). R_r, w_r, f_r are smooth functions of these: < 1e-10.
        THEN("R_f(t) turns at w_f in F and rho_r = rho_f + R_f p_r, t = " << t) {
          CHECK(so3_defect(r.R_f) < 1e-12);
          const Mat3 R_f_dot = test::d1([&](double s) { return F.R_f(s); }, t, 1e-3);
          CHECK((R_f_dot - r.R_f * skew(F.omega_f_F)).cwiseAbs().maxCoeff() < 1e-10);
          CHECK((r.rho_r_W - (F.rho_f_W + r.R_f * p_r)).norm() < 1e-14);
          const Vec3 rho_r_dot = test::d1([&](double s) { return ref(s).rho_r_W; }, t, 1e-3);
          CHECK((r.v_r_F - r.R_f.transpose() * rho_r_dot).norm() < 1e-10);  // (3.79)
        }
        THEN("R_r in SO(3) and f_r R_r e3 = m (g e3 - rho_r''), t = " << t) {
          CHECK(so3_defect(r.R_r) < 1e-12);
          const Vec3 rho_r_ddot = test::d2([&](double s) { return ref(s).rho_r_W; }, t, 1e-2);
          const double d2_bound = 1e-8 * p_r.norm() * std::pow(F.omega_f_F.norm(), 6) / 90.0 + 1e-11;
          CHECK((r.f_r_N * r.R_r * e3 - m * (kGravity * e3 - rho_r_ddot)).norm() < m * d2_bound);  // (3.78b)
          CHECK(r.f_r_N > 0.0);
          CHECK(r.f_r_dot == Approx(test::d1([&](double s) { return ref(s).f_r_N; }, t, 1e-3)).margin(m * 1e-10));
        }
        THEN("omega_r, omega_r_dot are the rates of R_r(t) (3.78c), t = " << t) {
          const Mat3 R_r_dot = test::d1([&](double s) { return ref(s).R_r; }, t, 1e-3);
          CHECK((R_r_dot - r.R_r * skew(r.omega_r_B)).cwiseAbs().maxCoeff() < 1e-10);
          const Vec3 w_r_dot = test::d1([&](double s) { return ref(s).omega_r_B; }, t, 1e-3);
          CHECK((r.omega_r_dot_B - w_r_dot).norm() < 1e-10);
          CHECK(r.omega_r_B.norm() > 0.0);  // a rotating, off-centre reference tilts and turns
        }
      }
    }
  }
}

SCENARIO("reference_at of a still formation is hover", "[agent][reference]") {
  test::Rng rng(0x4ef0'0002);
  const double m = BodyParams{}.mass_kg;
  for (int trial = 0; trial < 5; ++trial) {
    Formation F;
    F.rho_f_W = rng.vec(-2.0, 2.0);
    F.R_f0 = rng.rotation().toRotationMatrix();
    const Vec3 p_r = rng.vec(-1.0, 1.0);
    GIVEN("omega_f = 0, random R_f0, trial " << trial) {
      const Reference r = reference_at(F, p_r, m, 1.7);
      THEN("f_r = m g, R_r = I, omega_r = 0, omega_r_dot = 0, v_r = 0") {
        CHECK(r.f_r_N == Approx(m * kGravity).epsilon(4e-16));
        CHECK(r.f_r_dot == 0.0);
        CHECK(r.R_r == Mat3::Identity());
        CHECK(r.omega_r_B == Vec3::Zero());
        CHECK(r.omega_r_dot_B == Vec3::Zero());
        CHECK(r.v_r_F == Vec3::Zero());
        CHECK((r.R_f - F.R_f0).cwiseAbs().maxCoeff() == 0.0);
      }
    }
  }
}
