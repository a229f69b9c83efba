// Ground contact (the plane z = 0, NED) and free fall, and the actuator clamp.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "swarmsim/plant/dynamics.hpp"
#include "test_rng.hpp"

using namespace swarmsim;

namespace {
constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kH = 1e-3;  // plant step [s]
}  // namespace

SCENARIO("Free fall with f = 0 follows z0 + g t^2/2 exactly, then rests on the ground", "[plant][ground]") {
  GIVEN("a level drone at rest at 2 m altitude with zero thrust") {
    const BodyParams body;
    const double z0 = -2.0;
    DroneState x;
    x.rho_W = Vec3(0.5, -0.25, z0);
    const Command u{0.0, Vec3::Zero()};
    WHEN("it falls") {
      double worst_gap = 0.0, highest_z = -1.0;
      int k = 0;
      bool landed = false;
      for (; k < 2000; ++k) {
        const double t_next = (k + 1) * kH;
        const double z_exact_next = z0 + 0.5 * kGravity * t_next * t_next;
        x = plant::rk4_step(x, u, kH, body);
        highest_z = std::max(highest_z, x.rho_W.z());
        // Every RK4 stage of this step lies at or above z(t_next): free flight throughout.
        if (z_exact_next < 0.0) {
          worst_gap = std::max(worst_gap, std::abs(x.rho_W.z() - z_exact_next));
          CHECK(x.v_W.z() == Approx(kGravity * t_next).margin(64.0 * kEps * kGravity * t_next));
        } else if (!landed) {
          landed = true;
          const double t_touch = std::sqrt(-2.0 * z0 / kGravity);
          CHECK(t_next >= t_touch);
          CHECK(t_next < t_touch + kH);
        }
      }
      THEN("z(t) = z0 + g t^2/2 to roundoff (RK4 is exact on polynomials of degree <= 4)") {
        // Roundoff only: ~650 steps, a few ulps of |z0| per step.
        CHECK(worst_gap <= 650.0 * 8.0 * kEps * std::abs(z0));
      }
      THEN("it never goes below the ground and rests there, where it was, with no velocity") {
        CHECK(landed);
        CHECK(highest_z <= 0.0);
        CHECK(x.rho_W.z() == 0.0);
        CHECK(x.rho_W.x() == 0.5);
        CHECK(x.rho_W.y() == -0.25);
        CHECK(x.v_W.norm() == 0.0);
        CHECK(x.w_B.norm() == 0.0);
      }
    }
  }
  GIVEN("a tilted, spinning drone thrown downwards with some thrust") {
    const BodyParams body;
    DroneState x;
    x.rho_W = Vec3(0.0, 0.0, -0.5);
    x.v_W = Vec3(0.3, 0.1, 2.0);
    x.q_WB = Quat(Eigen::AngleAxisd(0.4, Vec3(1.0, 0.3, 0.0).normalized()));
    x.w_B = Vec3(1.0, -2.0, 0.5);
    const Command u{0.3 * body.mass_kg * kGravity, Vec3(1e-5, 0.0, -1e-5)};
    THEN("z never becomes positive and after landing nothing moves") {
      double highest_z = -1.0;
      for (int k = 0; k < 1000; ++k) {
        x = plant::rk4_step(x, u, kH, body);
        highest_z = std::max(highest_z, x.rho_W.z());
      }
      CHECK(highest_z <= 0.0);
      CHECK(x.rho_W.z() == 0.0);
      CHECK(x.v_W.norm() == 0.0);
      CHECK(x.w_B.norm() == 0.0);
    }
  }
}

SCENARIO("A drone on the ground whose thrust cannot lift it stays put", "[plant][ground]") {
  const BodyParams body;
  const double mg = body.mass_kg * kGravity;
  test::Rng rng(0x5eed'0002);
  for (const double f : {0.0, 0.5 * mg, 0.999 * mg}) {
    for (const double tilt : {0.0, 0.3}) {
      GIVEN("f = " << f / mg << " m g, tilt " << tilt << " rad, random torque") {
        DroneState x;
        x.rho_W = Vec3(1.0, 2.0, 0.0);
        x.q_WB = Quat(Eigen::AngleAxisd(tilt, Vec3(0.6, 0.8, 0.0)));
        const DroneState x0 = x;
        const Command u{f, rng.vec(-1e-4, 1e-4)};
        THEN("no motion at all over 1000 steps, not even below the ground") {
          REQUIRE(plant::resting_on_ground(x, u, body));
          for (int k = 0; k < 1000; ++k) x = plant::rk4_step(x, u, kH, body);
          CHECK(x.rho_W == x0.rho_W);
          CHECK(x.v_W == x0.v_W);
          // q is renormalised every step (the AngleAxis quaternion is unit only to an ulp): roundoff.
          CHECK(x.q_WB.angularDistance(x0.q_WB) <= 4.0 * kEps);
          CHECK(x.w_B == x0.w_B);
        }
      }
    }
  }
}

SCENARIO("A drone on the ground with f slightly above m g lifts off", "[plant][ground]") {
  GIVEN("a level drone at z = 0 and f = 1.01 m g") {
    const BodyParams body;
    const double f = 1.01 * body.mass_kg * kGravity;
    const double a_up = f / body.mass_kg - kGravity;  // upward acceleration [m/s^2]
    DroneState x;
    x.rho_W = Vec3(-1.0, 0.5, 0.0);
    REQUIRE_FALSE(plant::resting_on_ground(x, Command{f, Vec3::Zero()}, body));
    THEN("z(t) = -(f/m - g) t^2/2 exactly (polynomial), horizontal position unchanged") {
      double worst = 0.0;
      for (int k = 1; k <= 1000; ++k) {
        x = plant::rk4_step(x, Command{f, Vec3::Zero()}, kH, body);
        const double t = k * kH;
        worst = std::max(worst, std::abs(x.rho_W.z() + 0.5 * a_up * t * t));
      }
      // Roundoff: f/m - g cancels 2 digits (a_up ~ 0.1 m/s^2 from ~10), i.e. ~100 eps relative,
      // plus a few ulps per step accumulated over 1000 steps, on |z| <= 0.05 m.
      CHECK(worst <= 1e3 * 1e2 * kEps * 0.05);
      CHECK(x.rho_W.z() < -0.04);
      CHECK(x.rho_W.x() == -1.0);
      CHECK(x.rho_W.y() == 0.5);
    }
  }
}

SCENARIO("saturate() clamps thrust and each torque axis", "[plant]") {
  const plant::CommandLimits lim{0.05, 1.2, 2e-3};
  GIVEN("commands inside, below and above the limits") {
    THEN("inside is unchanged") {
      const Command s = plant::saturate(Command{0.7, Vec3(1e-3, -1e-3, 0.0)}, lim);
      CHECK(s.f_N == 0.7);
      CHECK(s.tau_B == Vec3(1e-3, -1e-3, 0.0));
    }
    THEN("below goes to the lower bound, above to the upper, per axis") {
      const Command lo = plant::saturate(Command{-3.0, Vec3(-1.0, 5e-3, -2e-3)}, lim);
      CHECK(lo.f_N == 0.05);
      CHECK(lo.tau_B == Vec3(-2e-3, 2e-3, -2e-3));
      const Command hi = plant::saturate(Command{9.0, Vec3(1.9e-3, -7.0, 3.0)}, lim);
      CHECK(hi.f_N == 1.2);
      CHECK(hi.tau_B == Vec3(1.9e-3, -2e-3, 2e-3));
    }
  }
}
