// The law's options (docs/MODELS.md): saturation in the law (§5.2) keeps the thrust and the tilt
// within their bounds with f_d, R_d, w_d defined; personal space (§5.2) is the gradient of (3.134)'s
// potential on s = d - 2 r, singular at contact, and (3.132) at r = 0; the take-off as flown climbs on
// its start x, y and hands over to the reference once its altitude first reaches it.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <vector>

#include "numdiff.hpp"
#include "swarmsim/agent/controller.hpp"
#include "swarmsim/agent/position_law.hpp"
#include "swarmsim/agent/thrust_saturation.hpp"
#include "swarmsim/core/so3.hpp"
#include "test_rng.hpp"

using namespace swarmsim;
using namespace swarmsim::agent;

namespace {
constexpr double kEps = std::numeric_limits<double>::epsilon();
const LawSaturation kSat{true, 0.0261, 1.3066, 0.6};  // the Mambo's thrust range (docs/MODELS.md), 0.6 rad

double tilt(const Vec3& T) { return std::atan2(std::hypot(T.x(), T.y()), T.z()); }
}  // namespace

TEST_CASE("saturation: the bounded thrust is within [f_min, f_max] and tilt_max, and unchanged inside", "[agent][law_options]") {
  test::Rng rng(12);
  int inside = 0, clamped = 0;
  for (int k = 0; k < 20000; ++k) {
    const Vec3 T = k % 2 ? rng.vec(-3.0, 3.0) : Vec3(rng.vec(-0.6, 0.6) + Vec3(0, 0, 0.7));  // half near hover
    const SaturatedThrust s = saturate_thrust(T, Vec3::Zero(), kSat);
    const double f = s.T.norm();
    INFO("T = " << T.transpose() << " -> " << s.T.transpose());
    CHECK(f >= kSat.f_min_N * (1 - 4 * kEps));
    CHECK(f <= kSat.f_max_N * (1 + 4 * kEps));
    CHECK(tilt(s.T) <= kSat.tilt_max_rad + 1e-12);
    CHECK(s.T.z() / f >= std::cos(kSat.tilt_max_rad) - 1e-12);  // f_3d > 0: (3.118) defined
    const bool within = T.z() >= kSat.f_min_N && T.norm() <= kSat.f_max_N && tilt(T) <= kSat.tilt_max_rad;
    if (within) {
      ++inside;
      CHECK(s.T == T);
      CHECK_FALSE(s.active);
    } else {
      ++clamped;
      CHECK(s.active);
    }
  }
  CHECK(inside > 100);
  CHECK(clamped > 100);
}

TEST_CASE("saturation: the rate is the derivative of the bounded thrust away from the switching points", "[agent][law_options]") {
  test::Rng rng(5);
  int checked = 0;
  for (int k = 0; k < 2000; ++k) {
    const Vec3 T0 = rng.vec(-2.0, 2.0), Td = rng.vec(-1.0, 1.0);
    auto path = [&](double t) { return saturate_thrust(T0 + t * Td, Vec3::Zero(), kSat).T; };
    const SaturatedThrust s = saturate_thrust(T0, Td, kSat);
    // skip a point where a bound switches within the difference stencil
    const double h = 1e-5;
    const bool same = saturate_thrust(T0 + 2 * h * Td, Vec3::Zero(), kSat).active == s.active &&
                      saturate_thrust(T0 - 2 * h * Td, Vec3::Zero(), kSat).active == s.active;
    if (!same) continue;
    const Vec3 num = test::d1(path, 0.0, h);
    INFO("T0 = " << T0.transpose() << " Td = " << Td.transpose());
    if ((num - s.T_dot).norm() > 1e-6 * (1 + Td.norm())) {
      // a kink between the z clamp and the two horizontal bounds inside the stencil: verify by a smaller step
      const Vec3 num2 = test::d1(path, 0.0, 1e-7);
      CHECK((num2 - s.T_dot).norm() <= 1e-4 * (1 + Td.norm()));
    }
    ++checked;
  }
  CHECK(checked > 1000);
}

TEST_CASE("saturation in the controller: a far-off drone gets a bounded thrust and a defined attitude", "[agent][law_options]") {
  ControllerConfig cfg;
  cfg.p_r_F = Vec3::Zero();
  cfg.formation.rho_f_W = Vec3(0, 0, -1.5);
  cfg.law.saturation = kSat;
  Controller c(cfg);
  ControllerConfig raw_cfg = cfg;
  raw_cfg.law.saturation = LawSaturation{};
  Controller raw(raw_cfg);
  test::Rng rng(3);
  int beyond = 0;
  for (int k = 0; k < 500; ++k) {
    DroneState x;
    x.rho_W = rng.vec(-20.0, 20.0);
    x.rho_W.z() = -std::abs(x.rho_W.z());
    x.v_W = rng.vec(-10.0, 10.0);
    const ControlOutput out = c.update(x, {}, 0.005 * k);
    const ControlOutput r = raw.update(x, {}, 0.005 * k);
    beyond += r.status == Status::thrust_singular || r.command.f_N > kSat.f_max_N;
    CHECK(out.status == Status::ok);
    CHECK(out.command.f_N >= kSat.f_min_N * (1 - 4 * kEps));
    CHECK(out.command.f_N <= kSat.f_max_N * (1 + 4 * kEps));
    CHECK(out.f_d.z() >= std::cos(kSat.tilt_max_rad) - 1e-12);
    CHECK(so3_defect(out.target.R_d) < 1e-12);
    CHECK((out.target.R_d * e3 - out.f_d).norm() < 1e-12);  // R_d e3 = f_d (3.118)
    CHECK(out.target.omega_d.allFinite());
  }
  CHECK(beyond > 100);  // the unsaturated law left the bounds (or was singular) there
}

TEST_CASE("personal space: (3.132) at r = 0, the gradient of (1/s - 1/s_r)^2 / 2, singular at d = 2 r", "[agent][law_options]") {
  const double d_r = 1.0, contact = 0.18;
  for (double d : {0.2, 0.3, 0.5, 0.9, 1.0, 1.4}) {
    const RepulsionWeight c0 = body_repulsion_weight(d, d_r, 0.0);
    CHECK(c0.w == Approx((d_r - d) / (d_r * std::pow(d, 4))).epsilon(8 * kEps).margin(1e-300));
    CHECK(c0.dw_dd == Approx((3 * d - 4 * d_r) / (d_r * std::pow(d, 5))).epsilon(16 * kEps));
    // w p = -grad_p W with W = (1/s - 1/s_r)^2 / 2, s = |p| - contact: dW/dd = -(s_r - s)/(s_r s^3)
    auto W = [&](double dd) {
      const double s = dd - contact, s_r = d_r - contact;
      return 0.5 * (1 / s - 1 / s_r) * (1 / s - 1 / s_r);
    };
    const RepulsionWeight c = body_repulsion_weight(d, d_r, contact);
    const double dW = test::d1(W, d, 1e-6);
    CHECK(-dW / d == Approx(c.w).epsilon(1e-6).margin(1e-9));  // grad_p W = W'(d) p / d
    auto w_of = [&](double dd) { return body_repulsion_weight(dd, d_r, contact).w; };
    CHECK(test::d1(w_of, d, 1e-6) == Approx(c.dw_dd).epsilon(1e-6).margin(1e-6));
  }
  // singular at contact: w (d - 2r)^3 -> 1 / (2r) (s_r / s_r) as d -> 2r+
  for (double eps : {1e-2, 1e-3, 1e-4}) {
    const double w = body_repulsion_weight(contact + eps, d_r, contact).w;
    CHECK(w * eps * eps * eps == Approx((d_r - contact - eps) / ((d_r - contact) * (contact + eps))).epsilon(1e-12));
  }
  CHECK(body_repulsion_weight(contact + 1e-4, d_r, contact).w > 1e11);
  // at and inside contact the term is left out and reported
  OwnErrors own{Vec3(0.5, 0, 0), Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  for (double d : {contact, contact - 0.01}) {
    NeighbourView nb{2, Vec3(-0.5, 0, 0), Vec3(d - 1.0, 0, 0), Vec3::Zero()};  // p_12 = p_12r + p_2e: d_12 = d
    const PositionLawResult r = position_law(own, std::span(&nb, 1), PositionGains{3, 1, 0.5}, Vec3::Zero(), contact);
    CHECK(r.status == PositionStatus::neighbour_coincident);
    CHECK(r.neighbours_dropped == 1);
    CHECK(r.u_e.allFinite());
  }
  // just outside contact it repels far more than (3.132) does
  NeighbourView nb{2, Vec3(-0.5, 0, 0), Vec3(contact + 0.01 - 1.0, 0, 0), Vec3::Zero()};
  const PositionGains g{3, 1, 0.5};
  const double body = position_law(own, std::span(&nb, 1), g, Vec3::Zero(), contact).u_e.x();
  const double centres = position_law(own, std::span(&nb, 1), g, Vec3::Zero(), 0.0).u_e.x();
  CHECK(body < 0.0);  // u_e is the error input: the drone's own acceleration -u_e points away (+x)
  CHECK(body < 100 * centres);
}

TEST_CASE("take-off: climbs on its start x, y, then tracks its reference once its altitude first reaches it", "[agent][law_options]") {
  ControllerConfig cfg;
  cfg.p_r_F = Vec3(1.0, 0.0, 0.0);
  cfg.formation.rho_f_W = Vec3(0, 0, -1.5);
  cfg.law.takeoff = TakeoffPhase{true, 0.0};
  cfg.start_W = Vec3(0.2, -0.1, 0.0);
  Controller c(cfg);
  DroneState x;
  x.rho_W = cfg.start_W;
  ControlOutput out = c.update(x, {}, 0.0);
  CHECK(c.in_takeoff());
  CHECK(out.u_e.x() == 0.0);  // no horizontal error against (x0, y0, z_r)
  CHECK(out.u_e.y() == 0.0);
  CHECK(out.u_e.z() == Approx(3.0 * 1.5));  // -kp p_e,z; the drone's acceleration -u_e is up (NED)
  CHECK(out.f_d.x() == 0.0);
  CHECK(out.f_d.y() == 0.0);
  // what it publishes stays (3.81) against its formation reference
  CHECK(c.error_state(x, 0.0).p_e_F.isApprox(Vec3(1.0 - 0.2, 0.1, -1.5)));
  x.rho_W.z() = -1.49;  // below the reference altitude: still climbing
  c.update(x, {}, 0.005);
  CHECK(c.in_takeoff());
  x.rho_W.z() = -1.5;  // reached
  out = c.update(x, {}, 0.010);
  CHECK_FALSE(c.in_takeoff());
  CHECK(out.u_e.x() == Approx(-3.0 * 0.8));
  // it does not come back: falling below again keeps the formation reference
  x.rho_W.z() = -1.0;
  c.update(x, {}, 0.015);
  CHECK_FALSE(c.in_takeoff());
  // hold: the phase lasts hold_s after the first reach
  cfg.law.takeoff.hold_s = 0.5;
  Controller h(cfg);
  x.rho_W = Vec3(0.2, -0.1, -1.6);
  h.update(x, {}, 1.0);
  CHECK(h.in_takeoff());
  h.update(x, {}, 1.495);
  CHECK(h.in_takeoff());
  h.update(x, {}, 1.5);
  CHECK_FALSE(h.in_takeoff());
}
