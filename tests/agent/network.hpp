#pragma once
// The position-error network (3.131) of n agents closed with position_law (3.132), integrated by RK4
// in the test: p_ie' = -S(w_f) p_ie + v_ie, v_ie' = -S(w_f) v_ie + u_ie.
#include <vector>

#include "swarmsim/agent/position_law.hpp"
#include "swarmsim/core/gains.hpp"
#include "swarmsim/core/so3.hpp"

namespace swarmsim::test {

struct Network {
  std::vector<Vec3> p_r;                  // references in F [m]
  std::vector<PositionGains> gains;
  Vec3 omega_f = Vec3::Zero();            // [rad/s] in F
  std::vector<Vec3> p_e, v_e;             // state

  std::size_t size() const { return p_r.size(); }

  std::vector<agent::NeighbourView> views_for(std::size_t i, const std::vector<Vec3>& p, const std::vector<Vec3>& v) const {
    std::vector<agent::NeighbourView> n;
    for (std::size_t j = 0; j < size(); ++j)
      if (j != i) n.push_back({static_cast<DroneId>(j), p_r[j], p[j], v[j]});
    return n;
  }

  // position_law for agent i at state (p, v), with own rates from (3.131) if u_for_rate is given.
  agent::PositionLawResult law(std::size_t i, const std::vector<Vec3>& p, const std::vector<Vec3>& v,
                               const Vec3& u_for_rate = Vec3::Zero()) const {
    const Mat3 S = skew(omega_f);
    const agent::OwnErrors own{p_r[i], p[i], v[i], -S * p[i] + v[i], -S * v[i] + u_for_rate};
    const auto n = views_for(i, p, v);
    return agent::position_law(own, n, gains[i], omega_f);
  }

  std::vector<Vec3> inputs(const std::vector<Vec3>& p, const std::vector<Vec3>& v) const {
    std::vector<Vec3> u(size());
    for (std::size_t i = 0; i < size(); ++i) u[i] = law(i, p, v).u_e;
    return u;
  }

  void rk4_step(double h) {
    const Mat3 S = skew(omega_f);
    const std::size_t n = size();
    auto deriv = [&](const std::vector<Vec3>& p, const std::vector<Vec3>& v, std::vector<Vec3>& dp,
                     std::vector<Vec3>& dv) {
      const std::vector<Vec3> u = inputs(p, v);
      dp.resize(n);
      dv.resize(n);
      for (std::size_t i = 0; i < n; ++i) {
        dp[i] = -S * p[i] + v[i];  // (3.131a)
        dv[i] = -S * v[i] + u[i];  // (3.131b)
      }
    };
    auto axpy = [&](const std::vector<Vec3>& x, const std::vector<Vec3>& d, double a) {
      std::vector<Vec3> y(n);
      for (std::size_t i = 0; i < n; ++i) y[i] = x[i] + a * d[i];
      return y;
    };
    std::vector<Vec3> p1, v1, p2, v2, p3, v3, p4, v4;
    deriv(p_e, v_e, p1, v1);
    deriv(axpy(p_e, p1, 0.5 * h), axpy(v_e, v1, 0.5 * h), p2, v2);
    deriv(axpy(p_e, p2, 0.5 * h), axpy(v_e, v2, 0.5 * h), p3, v3);
    deriv(axpy(p_e, p3, h), axpy(v_e, v3, h), p4, v4);
    for (std::size_t i = 0; i < n; ++i) {
      p_e[i] += h / 6.0 * (p1[i] + 2.0 * p2[i] + 2.0 * p3[i] + p4[i]);
      v_e[i] += h / 6.0 * (v1[i] + 2.0 * v2[i] + 2.0 * v3[i] + v4[i]);
    }
  }
};

}  // namespace swarmsim::test
