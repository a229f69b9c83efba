#include "swarmsim/sim/closest_approach.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace swarmsim::sim {

namespace {

// Closest point of r0 + w s to the origin over s in [0, span].
Approach linear_segment(const Vec3& r0, const Vec3& w, double span) {
  const double ww = w.squaredNorm();
  const double s = ww > 0.0 ? std::clamp(-r0.dot(w) / ww, 0.0, span) : 0.0;
  return {(r0 + w * s).norm(), s};
}

}  // namespace

Approach closest_approach_linear(const Vec3& r0, const Vec3& r1, double h) {
  const Approach a = linear_segment(r0, r1 - r0, 1.0);  // in units of the tick
  const double d1 = r1.norm();
  return d1 < a.d ? Approach{d1, h} : Approach{a.d, a.s * h};
}

Approach closest_approach_constant_acceleration(const Vec3& r0, const Vec3& w0, const Vec3& w1, double h) {
  const Vec3 a = (w1 - w0) / h;
  const auto r = [&](double s) { return Vec3(r0 + s * (w0 + (0.5 * s) * a)); };
  // g(s) = r . r' = c3 s^3 + c2 s^2 + c1 s + c0, half the derivative of |r|^2
  const double c3 = 0.5 * a.squaredNorm(), c2 = 1.5 * w0.dot(a), c1 = w0.squaredNorm() + r0.dot(a), c0 = r0.dot(w0);
  const auto g = [&](double s) { return ((c3 * s + c2) * s + c1) * s + c0; };
  // g is monotone between the roots of g' = 3 c3 s^2 + 2 c2 s + c1: at most three pieces of [0, h]
  std::array<double, 4> cut{0.0, h, h, h};
  int n = 1;
  const double A = 3.0 * c3, B = 2.0 * c2, C = c1;
  const auto keep = [&](double s) {
    if (s > 0.0 && s < h) cut[n++] = s;
  };
  if (A == 0.0) {
    if (B != 0.0) keep(-C / B);
  } else if (const double disc = B * B - 4.0 * A * C; disc > 0.0) {
    const double q = -0.5 * (B + std::copysign(std::sqrt(disc), B));
    keep(q / A);
    if (q != 0.0) keep(C / q);
  }
  std::sort(cut.begin(), cut.begin() + n);
  cut[n] = h;
  Approach best{r0.norm(), 0.0};
  if (const double d = r(h).norm(); d < best.d) best = {d, h};
  for (int p = 0; p < n; ++p) {  // a minimum of |r|^2 where g goes from - to + inside a piece: bisect it
    double lo = cut[p], hi = cut[p + 1];
    if (!(g(lo) < 0.0 && g(hi) > 0.0)) continue;
    for (int it = 0; it < 200 && lo < hi; ++it) {
      const double mid = 0.5 * (lo + hi);
      if (mid <= lo || mid >= hi) break;
      (g(mid) < 0.0 ? lo : hi) = mid;
    }
    for (const double s : {lo, hi})
      if (const double d = r(s).norm(); d < best.d) best = {d, s};
  }
  return best;
}

Approach closest_approach_bound(const Vec3& r0, const Vec3& w0, const Vec3& r1, const Vec3& w1, double h, double a_max) {
  const double half = 0.5 * h;
  const Approach from_start = linear_segment(r0, w0, half);  // s in [0, h/2]
  const Approach from_end = linear_segment(r1, -w1, half);   // h - s in [0, h/2]
  const double slack = 0.5 * a_max * half * half;           // a_max s^2 / 2 at s = h/2
  const Approach& near = from_start.d <= from_end.d ? from_start : from_end;
  const double s = &near == &from_start ? from_start.s : h - from_end.s;
  return {std::max(0.0, near.d - slack), s};
}

}  // namespace swarmsim::sim
