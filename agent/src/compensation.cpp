#include "swarmsim/agent/compensation.hpp"

#include <cmath>

#include "swarmsim/core/so3.hpp"

namespace swarmsim::agent {

namespace {
// exp(M t) of M = [[0, 1], [-a, -b]] in closed form: e^{st} (C I + S (M - s I)), s = -b/2,
// delta = b^2/4 - a; C, S = cosh, sinh/r (delta > 0), cos, sin/r (delta < 0), 1, t (delta = 0).
struct Flow2 {
  double pp, pv, vp, vv;
};
Flow2 flow2(double a, double b, double t) {
  const double s = -0.5 * b;
  const double delta = 0.25 * b * b - a;
  double C = 1.0, S = t;
  if (delta > 0.0) {
    const double r = std::sqrt(delta);
    C = std::cosh(r * t);
    S = std::sinh(r * t) / r;
  } else if (delta < 0.0) {
    const double r = std::sqrt(-delta);
    C = std::cos(r * t);
    S = std::sin(r * t) / r;
  }
  const double g = s == 0.0 ? 1.0 : std::exp(s * t);
  return {g * (C + 0.5 * b * S), g * S, -a * g * S, g * (C - 0.5 * b * S)};
}
}  // namespace

ErrorState compensate(const ErrorState& e, double age_s, Compensation mode, const PositionGains& sender,
                      const Vec3& omega_f_F) {
  if (mode == Compensation::none || !(age_s > 0.0) || !std::isfinite(age_s)) return e;
  ErrorState out = e;
  if (mode == Compensation::extrapolate) {  // u_e = 0: p + age v, v
    out.p_e_F = e.p_e_F + age_s * e.v_e_F;
  } else {  // u_e = -kp p_e - kv v_e per axis
    const Flow2 f = flow2(sender.kp, sender.kv, age_s);
    out.p_e_F = f.pp * e.p_e_F + f.pv * e.v_e_F;
    out.v_e_F = f.vp * e.p_e_F + f.vv * e.v_e_F;
  }
  if (!omega_f_F.isZero(0.0)) {  // the -S(w_f) part of (3.88): commutes with the rest
    const Mat3 Q = exp_so3(-omega_f_F * age_s);
    out.p_e_F = Q * out.p_e_F;
    out.v_e_F = Q * out.v_e_F;
  }
  return out;
}

}  // namespace swarmsim::agent
