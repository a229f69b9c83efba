// Time-varying references (core/path.hpp, core/formation.hpp reference_kinematics, agent reference_at):
// a circle's feedforward (thrust, tilt, body rates) against its hand-derived closed form, the waypoint
// septic's values and continuity, and every derivative of the kinematics against a central difference
// of the one below it (a rotating F with a moving centre and a drone path).
#include <catch2/catch.hpp>

#include <cmath>

#include "swarmsim/agent/reference.hpp"
#include "swarmsim/core/formation.hpp"
#include "swarmsim/core/so3.hpp"

using namespace swarmsim;

namespace {
Path circle(const Vec3& c, double r, double w, double phase) {
  Path p;
  p.kind = Path::Kind::circle;
  p.circle = {c, r, w, phase};
  return p;
}
Path waypoints(std::vector<Waypoint> w) {
  Path p;
  p.kind = Path::Kind::waypoints;
  p.waypoints = std::move(w);
  return p;
}
}  // namespace

TEST_CASE("a circling formation centre: the reference feedforward in closed form") {
  // rho_r = c + r (cos th, sin th, 0), th = w t: rho_r'' = -r w^2 (cos th, sin th, 0), so the reference
  // thrust T_r = m (g e3 - rho_r'') = m (a cos th, a sin th, g), a = r w^2: f_r = m sqrt(g^2 + a^2),
  // constant; the unit thrust n = (k cos th, k sin th, n3), k = a / sqrt(g^2 + a^2), n3 = g / sqrt(...).
  // (3.119) with n3' = 0: w_r = (-n2', n1', (n2 n1' - n1 n2') / (1 + n3)) = (-k w cos th, -k w sin th,
  // -k^2 w / (1 + n3)).
  const double m = 0.068, r = 0.5, w = 0.8;
  Formation F;
  F.rho_f_W = Vec3(0, 0, -1.5);
  F.centre = circle(Vec3(0.1, -0.2, 0), r, w, 0.0);
  const double a = r * w * w, N = std::hypot(kGravity, a), k = a / N, n3 = kGravity / N;
  for (double t : {0.0, 0.7, 3.3, 10.0}) {
    const agent::Reference ref = agent::reference_at(F, Vec3(0.5, 0, 0), m, t);
    const double th = w * t;
    INFO("t " << t);
    CHECK((ref.rho_r_W - (Vec3(0.6, -0.2, -1.5) + r * Vec3(std::cos(th), std::sin(th), 0))).norm() < 1e-14);
    CHECK((ref.v_r_F - r * w * Vec3(-std::sin(th), std::cos(th), 0)).norm() < 1e-14);
    CHECK(ref.f_r_N == Approx(m * N).epsilon(1e-14));
    CHECK(std::abs(ref.f_r_dot) < 1e-14);
    CHECK((ref.R_r * e3 - Vec3(k * std::cos(th), k * std::sin(th), n3)).norm() < 1e-14);
    const Vec3 w_r(-k * w * std::cos(th), -k * w * std::sin(th), -k * k * w / (1 + n3));
    CHECK((ref.omega_r_B - w_r).norm() < 1e-13);
    // w_r' by hand: d/dt of the above
    const Vec3 w_r_dot(k * w * w * std::sin(th), -k * w * w * std::cos(th), 0.0);
    CHECK((ref.omega_r_dot_B - w_r_dot).norm() < 1e-12);
  }
}

TEST_CASE("waypoints: rest to rest along the septic, held before and after") {
  const Path p = waypoints({{1.0, Vec3(0, 0, 0)}, {3.0, Vec3(1, -2, 0.5)}, {4.0, Vec3(1, -2, 0.5)}});
  const Vec3 step(1, -2, 0.5);
  CHECK(p.at(0.0).d[0] == Vec3::Zero());
  CHECK(p.at(0.5).d[1] == Vec3::Zero());
  // Midpoint u = 1/2: s = 1/2, s' = 35/16 / T, s'' = 0 (odd symmetry), s''' = -105/4... by hand:
  // s'''(1/2) = 840/2 - 5040/4 + 8400/8 - 4200/16 = 420 - 1260 + 1050 - 262.5 = -52.5.
  const PathPoint mid = p.at(2.0);
  const double T = 2.0;
  CHECK((mid.d[0] - 0.5 * step).norm() < 1e-15);
  CHECK((mid.d[1] - 35.0 / 16.0 / T * step).norm() < 1e-14);
  CHECK(mid.d[2].norm() < 1e-13);
  CHECK((mid.d[3] - (-52.5) / (T * T * T) * step).norm() < 1e-12);
  // Velocity, acceleration and jerk vanish at both ends; the last waypoint is held.
  for (double t : {1.0 + 1e-9, 3.0 - 1e-9}) {
    const PathPoint q = p.at(t);
    CHECK(q.d[1].norm() < 1e-6);
    CHECK(q.d[2].norm() < 1e-6);
    CHECK(q.d[3].norm() < 1e-6);
  }
  CHECK(p.at(3.5).d[0] == step);
  CHECK(p.at(9.0).d[0] == step);
  CHECK(p.at(9.0).d[1] == Vec3::Zero());
}

TEST_CASE("reference kinematics: each derivative is the rate of the one below (rotating F, moving centre, path)") {
  Formation F;
  F.rho_f_W = Vec3(0.3, 0.1, -1.5);
  F.R_f0 = exp_so3(Vec3(0.1, -0.05, 0.4));
  F.omega_f_F = Vec3(0.05, -0.1, 0.3);
  F.centre = waypoints({{0.0, Vec3(0, 0, 0)}, {4.0, Vec3(1.0, 0.5, -0.3)}});
  const Path own = circle(Vec3(0.2, 0, 0), 0.3, 1.1, 0.4);
  const Vec3 p_r(-0.5, 0.2, 0.1);
  const double h = 1e-4;
  for (double t : {0.5, 1.9, 3.2}) {
    const ReferenceKinematics k = reference_kinematics(F, p_r, own, t);
    const ReferenceKinematics kp = reference_kinematics(F, p_r, own, t + h), km = reference_kinematics(F, p_r, own, t - h);
    for (int n = 1; n < 5; ++n) {
      const Vec3 diff = (kp.rho_W[n - 1] - km.rho_W[n - 1]) / (2 * h);
      INFO("t " << t << " derivative " << n);
      CHECK((diff - k.rho_W[n]).norm() < 1e-6 * (1.0 + k.rho_W[n].norm()));
    }
    CHECK((k.v_r_F - k.R_f.transpose() * k.rho_W[1]).norm() < 1e-14);  // (3.79)
    CHECK((k.p_r_F - (p_r + own.at(t).d[0])).norm() < 1e-15);
    // (3.81b) for a drone at rest on the reference path: v_e = v_r
    DroneState x;
    x.rho_W = k.rho_W[0];
    const ErrorState e = error_state_of(F, 1, p_r, own, x, t);
    CHECK(e.p_e_F.norm() < 1e-14);
    CHECK((e.v_e_F - k.v_r_F).norm() < 1e-14);
  }
}

TEST_CASE("no path: the constant-reference functions, bit for bit") {
  Formation F;
  F.rho_f_W = Vec3(0, 0, -1.5);
  F.omega_f_F = Vec3(0, 0, 0.2);
  DroneState x;
  x.rho_W = Vec3(0.1, 0.2, -0.3);
  x.v_W = Vec3(0.3, -0.1, 0.0);
  const ErrorState a = error_state_of(F, 1, Vec3(0.5, 0, 0), x, 1.3);
  const ErrorState b = error_state_of(F, 1, Vec3(0.5, 0, 0), Path{}, x, 1.3);
  CHECK(a.p_e_F == b.p_e_F);
  CHECK(a.v_e_F == b.v_e_F);
}
