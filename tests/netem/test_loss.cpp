// Loss processes against closed forms. Bounds are stated per case; the seeds are fixed, so a
// false alarm (probability < 1e-5 per check at >= 4.5 sigma) would be reproducible, not flaky.
#include <catch2/catch.hpp>
#include <cmath>

#include "harness.hpp"

using namespace swarmsim;
using namespace swarmsim::netem;
using namespace swarmsim::netem::test;

namespace {
LinkConfig best_effort_loss(double p) {
  LinkConfig c;
  c.loss = p;
  return c;
}
double lost_fraction(const Trace& tr, std::size_t begin = 0, std::size_t end = SIZE_MAX) {
  end = std::min(end, tr.sends.size());
  std::size_t lost = 0;
  for (std::size_t i = begin; i < end; ++i) lost += tr.sends[i].lost;
  return double(lost) / double(end - begin);
}
}  // namespace

TEST_CASE("i.i.d. loss rate is binomial around p", "[netem][loss]") {
  const std::int64_t n = 100000;
  for (const double p : {0.01, 0.1, 0.5}) {
    Link link(best_effort_loss(p), derive_seed(3, 1, 2), kTick);
    const Trace tr = run(link, n, false);
    const double sigma = std::sqrt(p * (1 - p) / double(n));  // binomial
    INFO("p = " << p);
    CHECK(std::abs(lost_fraction(tr) - p) < 4.5 * sigma);
    CHECK(link.stats().lost == std::int64_t(std::llround(lost_fraction(tr) * double(n))));
  }
}

TEST_CASE("Gilbert-Elliott: stationary loss rate and mean burst length", "[netem][loss]") {
  const std::int64_t n = 1000000;
  SECTION("loss_in_good = 0, loss_in_bad = 1: losses are the bad state") {
    LinkConfig c;
    c.burst = {0.01, 0.1, 0.0, 1.0};
    Link link(c, derive_seed(5, 1, 2), kTick);
    const Trace tr = run(link, n, false);
    const double pgb = 0.01, pbg = 0.1;
    const double pi_bad = pgb / (pgb + pbg);
    // Mean of a two-state chain's indicator: asymptotic variance pi_B pi_G (1 + l) / (1 - l) / n
    // with l = 1 - pgb - pbg the chain's second eigenvalue.
    const double lambda = 1.0 - pgb - pbg;
    const double sigma = std::sqrt(pi_bad * (1 - pi_bad) * (1 + lambda) / (1 - lambda) / double(n));
    CHECK(std::abs(lost_fraction(tr) - pi_bad) < 5.0 * sigma);
    // Bursts (runs of losses) are geometric with mean 1/pbg and variance (1 - pbg)/pbg^2.
    std::int64_t runs = 0, lost = 0;
    for (std::size_t i = 0; i < tr.sends.size(); ++i) {
      lost += tr.sends[i].lost;
      runs += tr.sends[i].lost && (i == 0 || !tr.sends[i - 1].lost);
    }
    REQUIRE(runs > 1000);
    const double mean_burst = double(lost) / double(runs);
    CHECK(std::abs(mean_burst - 1.0 / pbg) < 5.0 * std::sqrt((1 - pbg) / (pbg * pbg) / double(runs)));
  }
  SECTION("fractional losses in both states") {
    const double pgb = 0.02, pbg = 0.2, lg = 0.01, lb = 0.6;
    LinkConfig c;
    c.burst = {pgb, pbg, lg, lb};
    Link link(c, derive_seed(6, 1, 2), kTick);
    const Trace tr = run(link, n, false);
    const double pi_bad = pgb / (pgb + pbg), pi_good = 1 - pi_bad;
    const double expected = pi_good * lg + pi_bad * lb;
    // X_k = l(S_k) + e_k, e_k independent given the chain: variance = (lb - lg)^2 x chain
    // indicator variance + E[l (1 - l)].
    const double lambda = 1.0 - pgb - pbg;
    const double var = (lb - lg) * (lb - lg) * pi_bad * pi_good * (1 + lambda) / (1 - lambda) +
                       pi_good * lg * (1 - lg) + pi_bad * lb * (1 - lb);
    CHECK(std::abs(lost_fraction(tr) - expected) < 5.0 * std::sqrt(var / double(n)));
  }
}

TEST_CASE("start-up window loses with its probability, and only inside the window", "[netem][loss]") {
  LinkConfig c;
  c.startup = {10.0, 0.3};
  Link link(c, derive_seed(8, 2, 1), kTick);
  const Trace tr = run(link, 4000);  // 20 s: 2000 sends inside [0, 10), 2000 after
  const double sigma = std::sqrt(0.3 * 0.7 / 2000.0);
  CHECK(std::abs(lost_fraction(tr, 0, 2000) - 0.3) < 4.5 * sigma);
  CHECK(lost_fraction(tr, 2000) == 0.0);
}

TEST_CASE("scheduled dropout: best_effort loses exactly the samples sent inside it", "[netem][loss]") {
  LinkConfig c;
  c.dropouts = {{1.0, 0.3}};  // [1.0, 1.3): ticks 200..259
  Link link(c, 1, kTick);
  const Trace tr = run(link, 400);
  for (std::int64_t k = 0; k < 400; ++k) {
    INFO("k = " << k);
    CHECK(tr.sends[std::size_t(k)].lost == (k >= 200 && k < 260));
  }
  CHECK(link.stats().lost == 60);
  CHECK(link.stats().longest_outage_s == Approx(0.3).margin(1e-12));  // 60 stale reads x 5 ms
}

TEST_CASE("random dropouts: the time share of outages is 1 - exp(-rate mean_duration)", "[netem][loss]") {
  // Poisson starts (rate r) with exponential durations (mean m) form an M/M/inf queue whose
  // count at a time is Poisson(rho), rho = r m: the link is down with probability 1 - e^-rho.
  const double r = 1.0, m = 0.1, rho = r * m, T = 10000.0;
  LinkConfig c;
  c.random_dropouts = {r, m};
  Link link(c, derive_seed(11, 3, 4), kTick);
  const std::int64_t n = std::llround(T / kTick);
  const Trace tr = run(link, n, false);
  const double p_down = 1.0 - std::exp(-rho);
  // Variance of the time average over T: (1/T) int Cov, Cov(tau) = e^-2rho (e^{rho e^-|tau|/m} - 1),
  // int = 2 e^-2rho m I(rho), I(rho) = sum_k rho^k / (k k!); plus tick p (1-p) / T for sampling.
  double I = 0.0, term = 1.0;
  for (int k = 1; k < 20; ++k) {
    term *= rho / k;
    I += term / k;
  }
  const double var = (2.0 * std::exp(-2.0 * rho) * m * I + kTick * p_down * (1 - p_down)) / T;
  CHECK(std::abs(lost_fraction(tr) - p_down) < 5.0 * std::sqrt(var));
}
