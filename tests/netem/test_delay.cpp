// Delay distributions against their analytic CDFs (Kolmogorov-Smirnov distance bounded by the
// DKW inequality), drift, and best_effort reordering against an independent reading of the spec.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <functional>

#include "harness.hpp"

using namespace swarmsim;
using namespace swarmsim::netem;
using namespace swarmsim::netem::test;

namespace {
double Phi(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

// Jitter draws as seen end to end: t_deliver - t_send - delay_s, from n lossless sends.
std::vector<double> jitters(const LinkConfig& c, std::int64_t n, std::uint64_t seed) {
  Link link(c, seed, kTick);
  link.preroll(resting());
  std::vector<double> out;
  for (std::int64_t k = 0; k < n; ++k) {
    const SendResult r = link.send(sample_at(k));
    out.push_back(*r.t_deliver_s - t_of(k) - c.delay_s);
  }
  return out;
}

// sup |F_n - F|. DKW: P(D > eps) <= 2 exp(-2 n eps^2); eps for alpha = 1e-6.
double ks_distance(std::vector<double> x, const std::function<double(double)>& F) {
  std::sort(x.begin(), x.end());
  const double n = double(x.size());
  double d = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double f = F(x[i]);
    d = std::max({d, f - double(i) / n, double(i + 1) / n - f});
  }
  return d;
}
double dkw_eps(double n) { return std::sqrt(std::log(2.0 / 1e-6) / (2.0 * n)); }
// Delivery times are whole nanoseconds: the draw moves by <= 1 ns, so F moves by <= 1 ns x max
// density; the densities below are < 1e3 /s, hence a slack of 1e-6.
constexpr double kRoundingSlack = 1e-6;
constexpr std::int64_t kN = 100000;
}  // namespace

TEST_CASE("uniform jitter has the uniform CDF on [a, b]", "[netem][delay]") {
  LinkConfig c;
  c.delay_s = 0.1;
  c.jitter.dist = JitterDist::uniform;
  c.jitter.a_s = -0.02;
  c.jitter.b_s = 0.03;
  const auto x = jitters(c, kN, 21);
  CHECK(*std::min_element(x.begin(), x.end()) >= -0.02 - 1e-9);
  CHECK(*std::max_element(x.begin(), x.end()) <= 0.03 + 1e-9);
  const double d = ks_distance(x, [](double v) { return std::clamp((v + 0.02) / 0.05, 0.0, 1.0); });
  CHECK(d < dkw_eps(kN) + kRoundingSlack);
}

TEST_CASE("normal jitter: N(0, sigma^2), truncated at delay + x >= 0", "[netem][delay]") {
  SECTION("far from the truncation (delay = 25 sigma): plain normal") {
    LinkConfig c;
    c.delay_s = 0.25;
    c.jitter.dist = JitterDist::normal;
    c.jitter.sigma_s = 0.01;
    const double d = ks_distance(jitters(c, kN, 22), [](double v) { return Phi(v / 0.01); });
    CHECK(d < dkw_eps(kN) + kRoundingSlack);
  }
  SECTION("delay = 0: half-normal, F(x) = 2 Phi(x / sigma) - 1") {
    LinkConfig c;
    c.jitter.dist = JitterDist::normal;
    c.jitter.sigma_s = 0.02;
    const auto x = jitters(c, kN, 23);
    CHECK(*std::min_element(x.begin(), x.end()) >= 0.0);
    const double d = ks_distance(x, [](double v) { return std::max(0.0, 2.0 * Phi(v / 0.02) - 1.0); });
    CHECK(d < dkw_eps(kN) + kRoundingSlack);
  }
}

TEST_CASE("lognormal jitter: F(x) = Phi((ln x - mu) / sigma)", "[netem][delay]") {
  LinkConfig c;
  c.delay_s = 0.05;
  c.jitter.dist = JitterDist::lognormal;
  c.jitter.mu_log = std::log(0.02);
  c.jitter.sigma_log = 1.0;
  const double mu = std::log(0.02);
  const double d = ks_distance(jitters(c, kN, 24), [mu](double v) {
    return v <= 0.0 ? 0.0 : Phi((std::log(v) - mu) / 1.0);
  });
  CHECK(d < dkw_eps(kN) + kRoundingSlack);
}

TEST_CASE("pareto jitter: F(x) = 1 - (scale / x)^shape for x >= scale", "[netem][delay]") {
  LinkConfig c;
  c.jitter.dist = JitterDist::pareto;
  c.jitter.scale_s = 0.01;
  c.jitter.shape = 1.5;
  const auto x = jitters(c, kN, 25);
  CHECK(*std::min_element(x.begin(), x.end()) >= 0.01 - 1e-9);
  const double d = ks_distance(x, [](double v) { return v < 0.01 ? 0.0 : 1.0 - std::pow(0.01 / v, 1.5); });
  CHECK(d < dkw_eps(kN) + kRoundingSlack);
  // The analytic quantiles too: x_q = scale (1 - q)^(-1/shape); the empirical q-quantile's CDF
  // value lies within eps of q by the same DKW event.
  auto sorted = x;
  std::sort(sorted.begin(), sorted.end());
  for (const double q : {0.5, 0.9, 0.99}) {
    const double xq = sorted[std::size_t(q * double(kN))];
    CHECK(std::abs((1.0 - std::pow(0.01 / xq, 1.5)) - q) < dkw_eps(kN) + 1.0 / double(kN));
  }
}

TEST_CASE("drift stretches the stream: delay = delay_s + drift t_send", "[netem][delay]") {
  LinkConfig c;
  c.delay_s = 0.05;
  c.drift = 0.1;
  Link link(c, 1, kTick);
  const Trace tr = run(link, 4000);  // 20 s
  for (std::int64_t k = 0; k < 4000; k += 97)
    CHECK(*tr.sends[std::size_t(k)].t_deliver_s - t_of(k) == Approx(0.05 + 0.1 * t_of(k)).margin(1e-9));
  // At t the receiver has read the samples sent up to (t - delay) / (1 + drift): seq = that / tick.
  const Reading& last = tr.reads.back();
  const double t_end = t_of(3999);
  CHECK(last.seq == std::int64_t(std::floor((t_end - 0.05) / 1.1 / kTick + 1e-9)));
  // Fewer samples than ticks arrive: about drift / (1 + drift) of the reads are not fresh.
  const auto stats = link.stats();
  const double stale_share = double(stats.stale_reads) / double(stats.reads - 10);  // 10 pre-roll ticks
  CHECK(stale_share == Approx(0.1 / 1.1).margin(0.005));
}

TEST_CASE("best_effort: jitter below one tick never reorders", "[netem][delay]") {
  // t_k + j_k < t_k + tick <= t_{k+1} + j_{k+1} for j in [0, tick).
  LinkConfig c;
  c.delay_s = 0.03;
  c.jitter.dist = JitterDist::uniform;
  c.jitter.b_s = 0.0049;
  Link link(c, 4, kTick);
  run(link, 20000, false);
  CHECK(link.stats().late == 0);
  CHECK(link.stats().superseded == 0);
}

TEST_CASE("best_effort: reads follow the spec when jitter reorders", "[netem][delay]") {
  // Independent O(n^2) reading of the spec from the channel's decisions (t_deliver per seq):
  // at t, use the highest seq delivered by t if it is above the last one used; a delivered
  // sample at or below the last used is late.
  LinkConfig c;
  c.delay_s = 0.02;
  c.jitter.dist = JitterDist::uniform;
  c.jitter.b_s = 0.03;  // six ticks: heavy reordering
  c.initial = Initial::none;
  Link link(c, 77, kTick);
  const std::int64_t n = 3000;
  const Trace tr = run(link, n);
  std::int64_t last_used = kNoSeq, late = 0;
  for (std::int64_t k = 0; k < n; ++k) {
    const std::int64_t now = ns_of(t_of(k)), before = k ? ns_of(t_of(k - 1)) : INT64_MIN;
    std::int64_t newest = kNoSeq;
    for (std::int64_t j = 0; j <= k; ++j) {
      const std::int64_t d = ns_of(*tr.sends[std::size_t(j)].t_deliver_s);
      if (d <= now) newest = std::max(newest, j);
      if (d <= now && d > before && j <= last_used) ++late;
    }
    const bool fresh = newest != kNoSeq && newest > last_used;
    if (fresh) last_used = newest;
    INFO("k = " << k);
    REQUIRE(tr.reads[std::size_t(k)].fresh == fresh);
    REQUIRE(tr.reads[std::size_t(k)].seq == last_used);
  }
  CHECK(link.stats().late > 0);
  CHECK(link.stats().late == late);
  CHECK(link.stats().delivered == n - std::int64_t(std::count_if(tr.sends.begin(), tr.sends.end(), [&](const SendResult& r) {
                                   return ns_of(*r.t_deliver_s) > ns_of(t_of(n - 1));
                                 })));
}
