// The virtual input (3.132) in the network (3.131): its rate, the second equilibrium (3.99)-(3.100)
// of the two-agent loop (3.91), the Lyapunov function (3.134)/(3.139), and the eigenvalues (3.108).
#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <cstring>
#include <limits>
#include <span>
#include <vector>

#include "network.hpp"
#include "numdiff.hpp"
#include "swarmsim/agent/position_law.hpp"
#include "swarmsim/core/so3.hpp"
#include "test_rng.hpp"

using namespace swarmsim;
using namespace swarmsim::agent;

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// References spread so that every d_ijr >= min_sep, and errors so that every start d_ij >= min_start.
test::Network random_network(test::Rng& rng, int n, const Vec3& omega_f, double k_avoid) {
  test::Network net;
  net.omega_f = omega_f;
  while (static_cast<int>(net.p_r.size()) < n) {
    const Vec3 p = rng.vec(-1.0, 1.0);
    bool ok = true;
    for (const Vec3& q : net.p_r) ok = ok && (p - q).norm() >= 0.6;
    if (ok) net.p_r.push_back(p);
  }
  for (int i = 0; i < n; ++i)
    net.gains.push_back(PositionGains{rng.uniform(1.0, 4.0), rng.uniform(0.5, 2.0), k_avoid});
  for (;;) {
    net.p_e.assign(n, Vec3::Zero());
    net.v_e.assign(n, Vec3::Zero());
    for (int i = 0; i < n; ++i) {
      net.p_e[i] = rng.vec(-0.5, 0.5);
      net.v_e[i] = rng.vec(-1.0, 1.0);
    }
    double d_min = 1e9;
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j)
        d_min = std::min(d_min, ((net.p_r[i] - net.p_e[i]) - (net.p_r[j] - net.p_e[j])).norm());
    if (d_min >= 0.3) return net;
  }
}

}  // namespace

SCENARIO("u_e_dot of (3.132) is the time derivative of u_e along the network (3.131)", "[agent][position]") {
  test::Rng rng(0x9051'0001);
  for (const int n : {3, 4}) {
    test::Network net = random_network(rng, n, rng.unit() * 0.8, 0.5);  // drawn outside: Catch reruns sections
    GIVEN(n << " agents, a rotating formation, k_avoid = 0.5, random per-agent gains") {
      const double h = 1e-3;
      const int steps = 2000;
      std::vector<std::vector<Vec3>> u(steps + 1);
      std::vector<std::vector<Vec3>> u_dot(steps + 1), p_hist(steps + 1), v_hist(steps + 1);
      for (int k = 0; k <= steps; ++k) {
        p_hist[k] = net.p_e;
        v_hist[k] = net.v_e;
        const std::vector<Vec3> uk = net.inputs(net.p_e, net.v_e);
        u[k] = uk;
        for (int i = 0; i < n; ++i) u_dot[k].push_back(net.law(i, net.p_e, net.v_e, uk[i]).u_e_dot);
        if (k < steps) net.rk4_step(h);
      }
      THEN("u_e_dot matches the five-point difference of the u_e samples") {
        // The difference errs h^4 |u^(5)|/30; |u^(5)| is bounded here by the fifth difference of the
        // samples (its own roundoff 32 eps |u|/h^5 ~ 1e2 is small against it), taken with a factor 2.
        // The samples' RK4 error is O(h^4) and smooth in t (its derivative is O(h^4) too); the
        // difference's roundoff is 2 eps |u|/h < 1e-11.
        double u5 = 0.0;
        for (int k = 2; k + 3 <= steps; ++k)
          for (int i = 0; i < n; ++i)
            u5 = std::max(u5, (u[k + 3][i] - 5.0 * u[k + 2][i] + 10.0 * u[k + 1][i] - 10.0 * u[k][i] +
                               5.0 * u[k - 1][i] - u[k - 2][i]).norm() / std::pow(h, 5));
        const double bound = 2.0 * std::pow(h, 4) * u5 / 30.0 + 1e-11;
        double worst = 0.0;
        for (int k = 2; k <= steps - 2; ++k)
          for (int i = 0; i < n; ++i) {
            const Vec3 num = (-u[k + 2][i] + 8.0 * u[k + 1][i] - 8.0 * u[k - 1][i] + u[k - 2][i]) / (12.0 * h);
            worst = std::max(worst, (num - u_dot[k][i]).norm());
          }
        CHECK(worst < bound);
        CHECK(bound < 1e-7);  // the check is not vacuous: u_e_dot is O(1-10) m/s^3 here
        // And it can fail: leaving u_e out of v_e_dot (an inconsistent rate) is far outside the bound.
        double worst_inconsistent = 0.0;
        net.p_e = p_hist[steps / 2];
        net.v_e = v_hist[steps / 2];
        for (int i = 0; i < n; ++i) {
          const Vec3 num = (-u[steps / 2 + 2][i] + 8.0 * u[steps / 2 + 1][i] - 8.0 * u[steps / 2 - 1][i] +
                            u[steps / 2 - 2][i]) / (12.0 * h);
          worst_inconsistent = std::max(worst_inconsistent, (num - net.law(i, net.p_e, net.v_e).u_e_dot).norm());
        }
        CHECK(worst_inconsistent > 1e3 * bound);
      }
    }
  }
}

namespace {

// (3.74b), from (3.98)-(3.99) with p_12 = p_12r - p_1e + p_2e: the second equilibrium distance.
double second_equilibrium_distance(double k1, double k3, double k5, double d_r) {
  auto g = [&](double d) {
    return k1 * k3 * d_r * std::pow(d, 4) + k1 * k3 * d_r * d_r * std::pow(d, 3) + (k1 + k3) * k5 * d -
           (k1 + k3) * k5 * d_r;
  };
  double lo = 0.0, hi = d_r;  // g(0) < 0 < g(d_r), g increasing on d > 0
  for (int it = 0; it < 200 && hi - lo > 4.0 * kEps * d_r; ++it) {
    const double mid = 0.5 * (lo + hi);
    (g(mid) > 0.0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

SCENARIO("The two-agent loop (3.91) on the reference line ends at the second equilibrium (3.99)-(3.100)",
         "[agent][position]") {
  GIVEN("references -+0.5 m on x, the drones started swapped at +-0.3 m at rest, k1 != k3, k2 != k4") {
    // Our signs: p_12 = p_12r - p_1e + p_2e, u_1e = -k1 p_1e - k2 v_1e - k5 c p_12,
    // u_2e = -k3 p_2e - k4 v_2e + k5 c p_12, c = (d_r - d)/(d_r d^4) (3.96).
    const double k1 = 3.0, k2 = 1.2, k3 = 1.5, k4 = 0.8, k5 = 0.5;
    test::Network net;
    net.p_r = {Vec3(-0.5, 0.0, 0.0), Vec3(0.5, 0.0, 0.0)};
    net.gains = {PositionGains{k1, k2, k5}, PositionGains{k3, k4, k5}};
    net.p_e = {net.p_r[0] - Vec3(0.3, 0.0, 0.0), net.p_r[1] - Vec3(-0.3, 0.0, 0.0)};  // p_e = p_r - p
    net.v_e = {Vec3::Zero(), Vec3::Zero()};
    const Vec3 p12r = net.p_r[0] - net.p_r[1];
    const double d_r = p12r.norm();

    // Equilibrium (3.98): v = 0, k1 p_1e = -k5 c p_12 = -k3 p_2e, so p_12r = p_12 + p_1e - p_2e =
    // [1 - (k1+k3) k5 c/(k1 k3)] p_12. On the line, p_12 is antiparallel to p_12r (the order cannot
    // change: d stays > 0 (3.97), and y = z = 0 stay exactly 0), so the bracket is -d_r/d: (3.74b).
    const double d = second_equilibrium_distance(k1, k3, k5, d_r);
    const double den = k1 * k3 * d_r * std::pow(d, 4) - (k1 + k3) * k5 * (d_r - d);
    // (3.100) with p_e = rho_r - rho: the thesis's (3.100a-b) carry the opposite sign (copied from
    // (3.75), written for rho~ = rho - rho_r = -p_e).
    const Vec3 p1e_eq = -k3 * k5 * (d_r - d) / den * p12r;
    const Vec3 p2e_eq = -k1 * k5 * (d - d_r) / den * p12r;

    // Line dynamics of (3.91) in x (written here from (3.96)): state (p_1e, v_1e, p_2e, v_2e).
    auto line = [&](const Eigen::Vector4d& s) {
      const double p12 = p12r.x() - s[0] + s[2], dd = std::abs(p12), c = (d_r - dd) / (d_r * std::pow(dd, 4));
      return Eigen::Vector4d(s[1], -k1 * s[0] - k2 * s[1] - k5 * c * p12, s[3], -k3 * s[2] - k4 * s[3] + k5 * c * p12);
    };
    const Eigen::Vector4d s_eq(p1e_eq.x(), 0.0, p2e_eq.x(), 0.0);
    REQUIRE(line(s_eq).norm() < 1e-12);  // it is an equilibrium of the test's own line model
    Eigen::Matrix4d A;
    for (int i = 0; i < 4; ++i) {
      const Eigen::Vector4d e = Eigen::Vector4d::Unit(i) * 1e-6;
      A.col(i) = (line(s_eq + e) - line(s_eq - e)) / 2e-6;  // error ~ 1e-12 |f'''|, roundoff 1e-10
    }
    const double sigma = Eigen::EigenSolver<Eigen::Matrix4d>(A).eigenvalues().real().maxCoeff();
    const double T = 60.0;
    // Stable on the line, and 60 s take a 1 m error below 1e-11 m along the slowest mode.
    REQUIRE(sigma < 0.0);
    REQUIRE(std::exp(sigma * T) < 1e-11);

    WHEN("integrated for 60 s at 1 kHz") {
      double d_min = 1e9;
      for (int k = 0; k < static_cast<int>(T * 1e3); ++k) {
        net.rk4_step(1e-3);
        d_min = std::min(d_min, ((net.p_r[0] - net.p_e[0]) - (net.p_r[1] - net.p_e[1])).norm());
      }
      THEN("the state is the second equilibrium, not the origin") {
        // Along the slowest line mode (sigma ~ -0.49/s) exp(sigma T) < 1e-11 of the 1 m start remains;
        // RK4 at 1 kHz converges to the same equilibrium (it is a fixed point of the step map).
        REQUIRE(d > 0.0);
        REQUIRE(d < d_r);
        CHECK((net.p_e[0] - p1e_eq).norm() < 1e-9);
        CHECK((net.p_e[1] - p2e_eq).norm() < 1e-9);
        CHECK(net.v_e[0].norm() < 1e-9);
        CHECK(net.v_e[1].norm() < 1e-9);
        CHECK(net.p_e[0].tail<2>().norm() == 0.0);  // stayed exactly on the line
        CHECK(net.p_e[1].tail<2>().norm() == 0.0);
        const Vec3 p12 = p12r - net.p_e[0] + net.p_e[1];
        CHECK(p12.norm() == Approx(d).margin(1e-9));
        CHECK(p12.dot(p12r) < 0.0);  // still swapped
        CHECK(d_min > 0.5 * d);      // never collided on the way
      }
      THEN("(3.98) holds there: u_e = 0 for both, k1 p_1e = -k3 p_2e") {
        const std::vector<Vec3> eq_p{p1e_eq, p2e_eq}, eq_v{Vec3::Zero(), Vec3::Zero()};
        const std::vector<Vec3> u = net.inputs(eq_p, eq_v);
        // u ~ k |p_e| with p_e from bisection to 4 eps: roundoff ~ 1e3 eps.
        CHECK(u[0].norm() < 1e-12);
        CHECK(u[1].norm() < 1e-12);
        CHECK((k1 * p1e_eq + k3 * p2e_eq).norm() < 1e-14);
      }
    }
  }
}

namespace {

// V (3.134) with per-agent kp_i: 1/2 sum_i (kp_i |p_ie|^2 + |v_ie|^2 + k_avoid sum_{j>i} (1/d_ij - 1/d_ijr)^2).
double lyapunov(const test::Network& net, const std::vector<Vec3>& p, const std::vector<Vec3>& v) {
  double V = 0.0;
  const std::size_t n = net.size();
  for (std::size_t i = 0; i < n; ++i) {
    V += 0.5 * (net.gains[i].kp * p[i].squaredNorm() + v[i].squaredNorm());
    for (std::size_t j = i + 1; j < n; ++j) {
      const Vec3 p_ijr = net.p_r[i] - net.p_r[j];
      const double d_ij = (p_ijr - p[i] + p[j]).norm(), d_ijr = p_ijr.norm();
      V += 0.5 * net.gains[0].k_avoid * std::pow(1.0 / d_ij - 1.0 / d_ijr, 2);
    }
  }
  return V;
}

double dissipation(const test::Network& net, const std::vector<Vec3>& v) {  // (3.139): sum kv_i |v_ie|^2
  double q = 0.0;
  for (std::size_t i = 0; i < net.size(); ++i) q += net.gains[i].kv * v[i].squaredNorm();
  return q;
}

}  // namespace

SCENARIO("V (3.134) never increases and dV/dt = -sum kv_i |v_ie|^2 (3.139)", "[agent][position][lyapunov]") {
  test::Rng rng(0x9051'0002);
  for (const int n : {3, 5}) {
    for (int trial = 0; trial < 3; ++trial) {
      test::Network net = random_network(rng, n, Vec3::Zero(), rng.uniform(0.2, 1.0));
      GIVEN(n << " agents, w_f = 0, random gains and start, trial " << trial) {
        const double h = 1e-3;
        const int steps = 8000;
        std::vector<double> V(steps + 1), Q(steps + 1);
        double d_min = 1e9;
        for (int k = 0; k <= steps; ++k) {
          V[k] = lyapunov(net, net.p_e, net.v_e);
          Q[k] = dissipation(net, net.v_e);
          for (int i = 0; i < n; ++i)
            for (int j = i + 1; j < n; ++j)
              d_min = std::min(d_min, ((net.p_r[i] - net.p_e[i]) - (net.p_r[j] - net.p_e[j])).norm());
          if (k < steps) net.rk4_step(h);
        }
        THEN("V is non-increasing step by step") {
          double worst_rise = -1e9;
          for (int k = 0; k < steps; ++k) worst_rise = std::max(worst_rise, V[k + 1] - V[k]);
          // One RK4 step errs h^5 |x^(5)| < 1e-15 * 1e3 here; V's own roundoff is ~ 10 eps V0.
          CHECK(worst_rise <= 1e-12 + 10.0 * kEps * V[0]);
          CHECK(V[steps] < V[0]);
          CHECK(d_min > 0.0);
        }
        THEN("dV/dt from a five-point difference equals -sum kv_i |v_ie|^2") {
          double worst = 0.0;
          for (int k = 2; k <= steps - 2; k += 10) {
            const double dV = (-V[k + 2] + 8.0 * V[k + 1] - 8.0 * V[k - 1] + V[k - 2]) / (12.0 * h);
            worst = std::max(worst, std::abs(dV + Q[k]));
          }
          // h^4 |V^(5)|/30 + RK4 sample error + roundoff eps V0/h (~ 1e-12): < 1e-9.
          CHECK(worst < 1e-9);
        }
      }
    }
  }
}

SCENARIO("The Jacobian (3.107) of the projected loop has the eigenvalues (3.108)", "[agent][position][eigen]") {
  test::Rng rng(0x9051'0003);
  for (int trial = 0; trial < 40; ++trial) {
    const double k1 = rng.uniform(0.1, 6.0), k2 = rng.uniform(0.1, 6.0);
    const Vec3 w_f = rng.unit() * rng.uniform(0.05, 3.0);
    const Vec3 p_r = rng.vec(-2.0, 2.0), p0 = rng.vec(-1.0, 1.0), v0 = rng.vec(-1.0, 1.0);  // drawn outside the sections
    GIVEN("k1 = " << k1 << ", k2 = " << k2 << ", |w_f| = " << w_f.norm()) {
      Eigen::Matrix<double, 6, 6> A;  // (3.107) as written in the thesis
      A << -skew(w_f), Mat3::Identity(), -k1 * Mat3::Identity(), -skew(w_f) - k2 * Mat3::Identity();
      // The product's loop: (3.131) of one agent closed with position_law (kp = k1, kv = k2, no avoidance), its
      // Jacobian column by column by a central difference at a random state (exact up to rounding: the law is
      // linear in (p_e, v_e) there, so the difference of step 1 has error ~ eps |f|).
      test::Network net;
      net.p_r = {p_r};
      net.gains = {PositionGains{.kp = k1, .kv = k2, .k_avoid = 0.0}};
      net.omega_f = w_f;
      const auto loop = [&](const Eigen::Matrix<double, 6, 1>& x) {
        const Vec3 p = x.head<3>(), v = x.tail<3>();
        Eigen::Matrix<double, 6, 1> dx;
        dx << -skew(w_f) * p + v, -skew(w_f) * v + net.inputs({p}, {v})[0];  // (3.131a-b)
        return dx;
      };
      Eigen::Matrix<double, 6, 1> x0;
      x0 << p0, v0;
      Eigen::Matrix<double, 6, 6> J;
      for (int k = 0; k < 6; ++k) {
        const Eigen::Matrix<double, 6, 1> e = Eigen::Matrix<double, 6, 1>::Unit(k);
        J.col(k) = (loop(x0 + e) - loop(x0 - e)) / 2.0;
      }
      // The eigenvalues are those of the product's loop; (3.107) must be that Jacobian.
      const Eigen::Matrix<std::complex<double>, 6, 1> lam = Eigen::EigenSolver<decltype(J)>(J).eigenvalues();
      // (3.108) evaluated in complex arithmetic (principal square roots): for 4 k1 > k2^2 the inner
      // root is real; otherwise it is imaginary and (3.108b-c) swap roles, giving the same set.
      using C = std::complex<double>;
      const double ww = w_f.squaredNorm();
      const C inner = std::sqrt(C((4.0 * k1 - k2 * k2) * ww, 0.0));
      const double disc = k2 * k2 - 4.0 * k1;
      std::vector<C> closed;
      for (const double s : {1.0, -1.0}) {
        closed.push_back(-k2 / 2.0 + s * 0.5 * std::sqrt(C(disc)));                       // (3.108a)
        closed.push_back(-k2 / 2.0 + s * 0.5 * std::sqrt(C(disc) - 4.0 * (ww + inner)));     // (3.108b)
        closed.push_back(-k2 / 2.0 + s * 0.5 * std::sqrt(C(disc) - 4.0 * (ww - inner)));     // (3.108c)
      }
      // Our derivation: -S(w_f) commutes with the blocks, its eigenvalues are 0, +-i|w_f|, so
      // lambda = mu + (-k2 +- sqrt(k2^2 - 4 k1))/2 with mu in {0, i|w_f|, -i|w_f|}.
      std::vector<C> derived;
      for (const double mu : {0.0, w_f.norm(), -w_f.norm()})
        for (const double s : {1.0, -1.0}) derived.push_back(C(0.0, mu) + (-k2 + s * std::sqrt(C(disc))) / 2.0);
      auto same_set = [&](const std::vector<C>& ref) {
        std::vector<bool> used(6, false);
        for (const C& z : ref) {
          int best = -1;
          for (int i = 0; i < 6; ++i)
            if (!used[i] && (best < 0 || std::abs(lam[i] - z) < std::abs(lam[best] - z))) best = i;
          // Eigen's QR on a 6x6 of norm <~ 10: backward error ~ 1e-14 * |A|; a near-double
          // eigenvalue (k2^2 ~ 4 k1) loses half the digits: sqrt(1e-14) ~ 1e-7.
          if (std::abs(lam[best] - z) > 1e-6) return false;
          used[best] = true;
        }
        return true;
      };
      THEN("all real parts are negative") {
        for (int i = 0; i < 6; ++i) CHECK(lam[i].real() < 0.0);
        for (int i = 0; i < 6; ++i) CHECK(lam[i].real() <= -k2 / 2.0 + 0.5 * std::sqrt(std::max(disc, 0.0)) + 1e-6);
      }
      THEN("(3.107) is the Jacobian of the loop closed with the product's position_law") {
        // Entries of magnitude <= 6 + 3, a few roundings each.
        CHECK((J - A).cwiseAbs().maxCoeff() <= 1e-13);
      }
      THEN("they are our derivation and (3.108)") {
        CHECK(same_set(derived));
        CHECK(same_set(closed));
      }
    }
  }
}

namespace {
bool same_bits(const Vec3& a, const Vec3& b) { return std::memcmp(a.data(), b.data(), sizeof(double) * 3) == 0; }
}  // namespace

SCENARIO("(3.132) over a receiver's neighbours as one run or as two runs around its own slot: the same bits",
         "[agent][position]") {
  // A shared array of every drone's view, read by receiver i without its own slot (Inbox::shared_views),
  // moves the blocks of 32 the sum is computed in; each neighbour's terms, and their order, must not move.
  test::Rng rng(20261217);
  constexpr std::size_t kDrones = 150;
  std::vector<NeighbourView> all(kDrones);
  for (std::size_t j = 0; j < kDrones; ++j) {
    all[j].id = static_cast<DroneId>(j + 1);
    all[j].p_jr_F = Vec3(0.7 * static_cast<double>(j % 15), 0.7 * static_cast<double>(j / 15), 0.0) + rng.vec(-0.05, 0.05);
    all[j].p_je_F = rng.vec(-0.2, 0.2);
    all[j].v_je_F = rng.vec(-1.0, 1.0);
  }
  const PositionGains gains{2.0, 1.5, 0.5};
  const Vec3 omega_f(0.0, 0.0, 0.3);
  const auto check = [&](std::size_t i) {
    OwnErrors own;
    own.p_r_F = all[i].p_jr_F;
    own.p_e = all[i].p_je_F;
    own.v_e = all[i].v_je_F;
    own.p_e_dot = rng.vec(-1.0, 1.0);
    own.v_e_dot = rng.vec(-1.0, 1.0);
    std::vector<NeighbourView> one_run;
    for (std::size_t j = 0; j < kDrones; ++j)
      if (j != i) one_run.push_back(all[j]);
    const std::span<const NeighbourView> s(all);
    const PositionLawResult a = position_law(own, one_run, gains, omega_f);
    const PositionLawResult b = position_law(own, Neighbours(s.first(i), s.subspan(i + 1)), gains, omega_f);
    CHECK(same_bits(a.u_e, b.u_e));
    CHECK(same_bits(a.u_e_dot, b.u_e_dot));
    CHECK(same_bits(a.repulsion_dot, b.repulsion_dot));
    CHECK(a.d_min == b.d_min);
    CHECK(a.status == b.status);
    CHECK(a.neighbours_dropped == b.neighbours_dropped);
    CHECK(a.u_e.allFinite());
  };
  GIVEN("every neighbour well apart") {
    for (std::size_t i : {0u, 1u, 31u, 32u, 33u, 64u, 75u, 148u, 149u}) {
      INFO("receiver index " << i);
      check(i);
    }
  }
  GIVEN("a neighbour whose sample is NaN (its block falls back to one neighbour at a time)") {
    all[40].p_je_F.x() = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t i : {0u, 20u, 39u, 41u, 100u}) {
      INFO("receiver index " << i);
      check(i);
    }
  }
}

// Moving references (core/path.hpp) make p_ijr' = p_ir' - p_jr' non-zero: the rate of (3.132) must then
// carry d/dt of p_ij through p_ijr' as well as through d_ijr'. Compared with a numerical derivative of
// u_e along smooth trajectories of every input, in a fixed and in a rotating formation frame, where
// what j sends obeys (3.88a): v_je = p_je' + w_f x p_je.
TEST_CASE("(3.132)'s rate with moving references equals the numerical derivative of u_e", "[agent][law]") {
  const PositionGains g{3.0, 1.0, 0.8};
  for (const Vec3& w_f : {Vec3(0.0, 0.0, 0.0), Vec3(0.1, -0.2, 0.3)}) {
    INFO("omega_f = " << w_f.transpose());
    // Own reference and errors, and three neighbours' references and errors, as polynomials in t.
    const auto p_ir = [](double t) { return Vec3(-0.5 + 0.3 * t, 0.1 - 0.2 * t * t, 0.05 * t); };
    const auto p_ir_dot = [](double t) { return Vec3(0.3, -0.4 * t, 0.05); };
    const auto p_ie = [](double t) { return Vec3(0.1 - 0.2 * t, 0.05 * t * t, -0.02 + 0.1 * t); };
    const auto p_ie_dot = [](double t) { return Vec3(-0.2, 0.1 * t, 0.1); };
    const auto v_ie = [](double t) { return Vec3(0.3 * t, -0.1 + 0.2 * t * t, 0.05); };
    const auto v_ie_dot = [](double t) { return Vec3(0.3, 0.4 * t, 0.0); };
    struct Traj {
      Vec3 r0, r1, e0, e1, e2;  // p_jr = r0 + r1 t; p_je = e0 + e1 t + e2 t^2
    };
    const std::vector<Traj> js{{{0.4, 0.0, 0.0}, {-0.25, 0.1, 0.0}, {0.05, -0.1, 0.0}, {0.1, 0.0, -0.2}, {0.02, 0.03, 0.0}},
                               {{0.0, 0.6, 0.1}, {0.0, -0.15, 0.2}, {-0.1, 0.0, 0.05}, {0.0, 0.2, 0.0}, {-0.05, 0.0, 0.04}},
                               {{-0.3, -0.5, 0.0}, {0.2, 0.2, -0.1}, {0.0, 0.05, 0.0}, {-0.1, -0.1, 0.1}, {0.0, -0.02, 0.0}}};
    const auto views = [&](double t) {
      std::vector<NeighbourView> v;
      for (std::size_t k = 0; k < js.size(); ++k) {
        const Traj& j = js[k];
        const Vec3 p_je = j.e0 + j.e1 * t + j.e2 * t * t;
        const Vec3 p_je_dot = j.e1 + 2.0 * j.e2 * t;
        v.push_back({static_cast<DroneId>(k + 2), j.r0 + j.r1 * t, p_je, p_je_dot + w_f.cross(p_je), j.r1});
      }
      return v;
    };
    const auto law = [&](double t) {
      const OwnErrors own{p_ir(t), p_ie(t), v_ie(t), p_ie_dot(t), v_ie_dot(t), p_ir_dot(t)};
      return position_law(own, views(t), g, w_f);
    };
    for (double t : {0.0, 0.37, 1.1}) {
      INFO("t = " << t);
      const PositionLawResult r = law(t);
      REQUIRE(r.status == PositionStatus::ok);
      REQUIRE(r.neighbours_dropped == 0);
      const Vec3 numeric = test::d1([&](double s) { return law(s).u_e; }, t, 1e-3);
      // Every p_ijr' here is at least 0.2 m/s and the weights c are O(1..10): the p_ijr' terms are O(1) m/s^3.
      CHECK((r.u_e_dot - numeric).norm() < 1e-7 * (1.0 + numeric.norm()));
    }
  }
}
