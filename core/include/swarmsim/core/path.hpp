#pragma once
// Time-varying references (thesis 5.2; docs/AGENT_MODEL.md, "references"): a path is an offset of
// a reference and its first four time derivatives, which the law's feedforward needs (the reference
// thrust and attitude (3.78b)-(3.78c) need rho_r'', their rates rho_r''' and rho_r''''). Pure data
// and closed forms. Frames: a drone's path is in F (added to its p_r), the formation centre's in W
// (added to rho_f).
#include <cmath>
#include <vector>

#include "swarmsim/core/types.hpp"

namespace swarmsim {

// d[0] position [m], d[1] velocity [m/s], d[2] acceleration, d[3] jerk, d[4] snap.
struct PathPoint {
  Vec3 d[5] = {Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
};

struct Waypoint {
  double t_s = 0.0;         // [s]
  Vec3 p = Vec3::Zero();    // offset [m]
  bool operator==(const Waypoint&) const = default;
};

// offset(t) = centre + radius (cos(rate t + phase), sin(rate t + phase), 0) in the path's frame.
struct CirclePath {
  Vec3 centre = Vec3::Zero();  // [m]
  double radius_m = 0.0;
  double rate_rad_s = 0.0;     // [rad/s]
  double phase_rad = 0.0;
  bool operator==(const CirclePath&) const = default;
};

struct Path {
  enum class Kind { none, waypoints, circle };
  Kind kind = Kind::none;
  // At waypoints[0].p until its time, then from each waypoint to the next, rest to rest along the
  // septic s(u) = 35u^4 - 84u^5 + 70u^6 - 20u^7 (velocity, acceleration and jerk 0 at both ends, so
  // the reference attitude and its rate are continuous), then at the last. Times strictly increasing.
  std::vector<Waypoint> waypoints;
  CirclePath circle;
  bool active() const { return kind != Kind::none; }
  bool operator==(const Path&) const = default;

  PathPoint at(double t) const {
    PathPoint out;
    if (kind == Kind::circle) {
      const double th = circle.rate_rad_s * t + circle.phase_rad, w = circle.rate_rad_s, r = circle.radius_m;
      const double c = std::cos(th), s = std::sin(th);
      out.d[0] = circle.centre + r * Vec3(c, s, 0.0);
      out.d[1] = r * w * Vec3(-s, c, 0.0);
      out.d[2] = -r * w * w * Vec3(c, s, 0.0);
      out.d[3] = r * w * w * w * Vec3(s, -c, 0.0);
      out.d[4] = r * w * w * w * w * Vec3(c, s, 0.0);
      return out;
    }
    if (kind != Kind::waypoints || waypoints.empty()) return out;
    if (t <= waypoints.front().t_s) {
      out.d[0] = waypoints.front().p;
      return out;
    }
    for (std::size_t i = 0; i + 1 < waypoints.size(); ++i) {
      const Waypoint& a = waypoints[i];
      const Waypoint& b = waypoints[i + 1];
      if (t >= b.t_s) continue;
      const double T = b.t_s - a.t_s, u = (t - a.t_s) / T;
      const double u2 = u * u, u3 = u2 * u, u4 = u3 * u, u5 = u4 * u, u6 = u5 * u, u7 = u6 * u;
      const double s[5] = {35 * u4 - 84 * u5 + 70 * u6 - 20 * u7,
                           (140 * u3 - 420 * u4 + 420 * u5 - 140 * u6) / T,
                           (420 * u2 - 1680 * u3 + 2100 * u4 - 840 * u5) / (T * T),
                           (840 * u - 5040 * u2 + 8400 * u3 - 4200 * u4) / (T * T * T),
                           (840 - 10080 * u + 25200 * u2 - 16800 * u3) / (T * T * T * T)};
      const Vec3 step = b.p - a.p;
      out.d[0] = a.p + s[0] * step;
      for (int n = 1; n < 5; ++n) out.d[n] = s[n] * step;
      return out;
    }
    out.d[0] = waypoints.back().p;
    return out;
  }
};

}  // namespace swarmsim
