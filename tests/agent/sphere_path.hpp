#pragma once
// A smooth path on the unit sphere with exact rates, written in the test (spherical coordinates).
#include <cmath>

#include "swarmsim/core/types.hpp"
#include "test_rng.hpp"

namespace swarmsim::test {

// A smooth path on the sphere with exact rates, written here: n = (sin th cos ph, sin th sin ph, cos th)
// with th(t), ph(t) cubic polynomials.
struct SpherePath {
  double a[4], b[4];  // th = sum a_k t^k, ph = sum b_k t^k
  static double poly(const double* c, double t) { return c[0] + t * (c[1] + t * (c[2] + t * c[3])); }
  static double poly_d(const double* c, double t) { return c[1] + t * (2 * c[2] + 3 * t * c[3]); }
  static double poly_dd(const double* c, double t) { return 2 * c[2] + 6 * t * c[3]; }
  Vec3 n(double t) const {
    const double th = poly(a, t), ph = poly(b, t);
    return Vec3(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
  }
  Vec3 n_dot(double t) const {
    const double th = poly(a, t), ph = poly(b, t), thd = poly_d(a, t), phd = poly_d(b, t);
    const Vec3 e_th(std::cos(th) * std::cos(ph), std::cos(th) * std::sin(ph), -std::sin(th));
    const Vec3 e_ph(-std::sin(th) * std::sin(ph), std::sin(th) * std::cos(ph), 0.0);
    return thd * e_th + phd * e_ph;
  }
  Vec3 n_ddot(double t) const {
    const double th = poly(a, t), ph = poly(b, t), thd = poly_d(a, t), phd = poly_d(b, t);
    const double thdd = poly_dd(a, t), phdd = poly_dd(b, t);
    const double st = std::sin(th), ct = std::cos(th), sp = std::sin(ph), cp = std::cos(ph);
    const Vec3 e_th(ct * cp, ct * sp, -st);
    const Vec3 e_ph(-st * sp, st * cp, 0.0);
    const Vec3 d_th_th(-st * cp, -st * sp, -ct);  // d e_th / d th
    const Vec3 d_th_ph(-ct * sp, ct * cp, 0.0);   // d e_th / d ph = d e_ph / d th
    const Vec3 d_ph_ph(-st * cp, -st * sp, 0.0);  // d e_ph / d ph
    return thdd * e_th + thd * (thd * d_th_th + phd * d_th_ph) + phdd * e_ph +
           phd * (thd * d_th_ph + phd * d_ph_ph);
  }
};

// Random path whose polar angle stays in [0.1, 2.6] rad on t in [0, 1] (n3 > cos 2.6 = -0.86).
inline SpherePath random_path(Rng& rng) {
  SpherePath p;
  p.a[0] = rng.uniform(0.3, 2.2);
  p.a[1] = rng.uniform(-0.3, 0.3);
  p.a[2] = rng.uniform(-0.3, 0.3);
  p.a[3] = rng.uniform(-0.1, 0.1);
  for (double& c : p.b) c = rng.uniform(-1.0, 1.0);  // |ph'| <= 6 rad/s
  return p;
}

}  // namespace swarmsim::test
