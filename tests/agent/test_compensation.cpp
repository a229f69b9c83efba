// Delay compensation (agent/compensation.hpp) against independent references: a constant-velocity
// neighbour's own error state later (exact to rounding), fine RK4 integrations of (3.88) with u_e = 0
// and with the tracking law, and the flow's group property.
#include <catch2/catch.hpp>

#include <cmath>

#include "swarmsim/agent/compensation.hpp"
#include "swarmsim/core/formation.hpp"
#include "swarmsim/core/so3.hpp"

using namespace swarmsim;
using agent::compensate;

namespace {

// (3.88) with u_e = -a p_e - b v_e, RK4 with n steps over t: the reference the closed form must match.
ErrorState integrate(const ErrorState& e0, double t, double a, double b, const Vec3& w_f, int n = 20000) {
  const Mat3 S = skew(w_f);
  auto f = [&](const Vec3& p, const Vec3& v, Vec3& dp, Vec3& dv) {
    dp = -S * p + v;
    dv = -S * v - a * p - b * v;
  };
  Vec3 p = e0.p_e_F, v = e0.v_e_F;
  const double h = t / n;
  for (int k = 0; k < n; ++k) {
    Vec3 k1p, k1v, k2p, k2v, k3p, k3v, k4p, k4v;
    f(p, v, k1p, k1v);
    f(p + 0.5 * h * k1p, v + 0.5 * h * k1v, k2p, k2v);
    f(p + 0.5 * h * k2p, v + 0.5 * h * k2v, k3p, k3v);
    f(p + h * k3p, v + h * k3v, k4p, k4v);
    p += h / 6 * (k1p + 2 * k2p + 2 * k3p + k4p);
    v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
  }
  return ErrorState{e0.id, p, v};
}

const ErrorState kE{7, Vec3(0.3, -0.2, 0.15), Vec3(-0.4, 0.25, 0.1)};

}  // namespace

TEST_CASE("extrapolate: a constant-velocity neighbour's error state later, exact to rounding") {
  // Neighbour j moves with constant velocity in W, its reference constant, F fixed: its error state
  // (3.81) at t_send + age is what compensation must give from the one at t_send.
  Formation F;
  F.rho_f_W = Vec3(0.2, -0.1, -1.5);
  F.R_f0 = exp_so3(Vec3(0.0, 0.0, 0.7));
  const Vec3 p_jr(0.5, 0.0, 0.0);
  const Vec3 rho0(-0.1375, 0.010, -0.3), v(0.8, -0.35, -0.6);
  for (double t_send : {0.0, 1.25, 7.005}) {
    for (double age : {0.005, 0.25, 0.3, 2.0}) {
      DroneState x0, x1;
      x0.rho_W = rho0 + v * t_send;
      x0.v_W = v;
      x1.rho_W = rho0 + v * (t_send + age);
      x1.v_W = v;
      const ErrorState e0 = error_state_of(F, 2, p_jr, x0, t_send);
      const ErrorState want = error_state_of(F, 2, p_jr, x1, t_send + age);
      const ErrorState got = compensate(e0, age, Compensation::extrapolate, PositionGains{}, F.omega_f_F);
      INFO("t_send " << t_send << " age " << age);
      CHECK(got.id == 2);
      // rounding only: a few ulp of the positions involved (|rho| < 10 m)
      CHECK((got.p_e_F - want.p_e_F).cwiseAbs().maxCoeff() <= 8 * 1.1e-16 * 10);
      CHECK(got.v_e_F == want.v_e_F);
    }
  }
}

TEST_CASE("extrapolate and model follow (3.88) as integrated, fixed and rotating F") {
  const PositionGains g{3.0, 1.0, 0.5};  // the thesis's kp = 3, kv = 1: underdamped (kv^2/4 < kp)
  const PositionGains over{0.5, 3.0, 0.0};  // kv^2/4 > kp: overdamped
  const PositionGains crit{2.25, 3.0, 0.0};  // kv^2/4 = kp: critical
  for (const Vec3& w_f : {Vec3(0, 0, 0), Vec3(0.0, 0.0, 0.4), Vec3(0.1, -0.2, 0.3)}) {
    for (double age : {0.01, 0.25, 1.5}) {
      INFO("w_f " << w_f.transpose() << " age " << age);
      const ErrorState ex = compensate(kE, age, Compensation::extrapolate, g, w_f);
      const ErrorState ex_ref = integrate(kE, age, 0.0, 0.0, w_f);
      CHECK((ex.p_e_F - ex_ref.p_e_F).norm() < 1e-11);
      CHECK((ex.v_e_F - ex_ref.v_e_F).norm() < 1e-11);
      for (const PositionGains& gg : {g, over, crit}) {
        const ErrorState m = compensate(kE, age, Compensation::model, gg, w_f);
        const ErrorState m_ref = integrate(kE, age, gg.kp, gg.kv, w_f);
        INFO("kp " << gg.kp << " kv " << gg.kv);
        CHECK((m.p_e_F - m_ref.p_e_F).norm() < 1e-11);
        CHECK((m.v_e_F - m_ref.v_e_F).norm() < 1e-11);
      }
    }
  }
}

TEST_CASE("compensation: a flow (a then b = a + b), identity at age 0 and for none") {
  const PositionGains g{3.0, 1.0, 0.0};
  const Vec3 w_f(0.05, 0.0, 0.3);
  for (Compensation c : {Compensation::extrapolate, Compensation::model}) {
    const ErrorState ab = compensate(compensate(kE, 0.1, c, g, w_f), 0.15, c, g, w_f);
    const ErrorState once = compensate(kE, 0.25, c, g, w_f);
    CHECK((ab.p_e_F - once.p_e_F).norm() < 1e-14);
    CHECK((ab.v_e_F - once.v_e_F).norm() < 1e-14);
    for (double age : {0.0, -0.1, std::nan("")}) {
      const ErrorState same = compensate(kE, age, c, g, w_f);
      CHECK(same.p_e_F == kE.p_e_F);
      CHECK(same.v_e_F == kE.v_e_F);
    }
  }
  const ErrorState none = compensate(kE, 0.3, Compensation::none, g, w_f);
  CHECK(none.p_e_F == kE.p_e_F);
  CHECK(none.v_e_F == kE.v_e_F);
  // The zero error state (a zeroed or empty reading) stays zero.
  const ErrorState zero = compensate(ErrorState{}, 0.3, Compensation::model, g, w_f);
  CHECK(zero.p_e_F.isZero(0.0));
  CHECK(zero.v_e_F.isZero(0.0));
}
