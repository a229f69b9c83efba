// Quantiles within 1/256 (relative) of the exact nearest-rank quantile; count/min/max exact.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <vector>

#include "swarmsim/netem/log_histogram.hpp"
#include "swarmsim/netem/rng.hpp"

using namespace swarmsim::netem;

TEST_CASE("log histogram quantiles", "[netem][stats]") {
  Rng rng(3);
  LogHistogram h;
  std::vector<std::int64_t> v;
  for (int i = 0; i < 50000; ++i) {
    const auto x = std::int64_t(std::exp(10.0 + 8.0 * rng.uniform()));  // 2e4 .. 6e7 ns
    v.push_back(x);
    h.add(x);
  }
  std::sort(v.begin(), v.end());
  CHECK(h.count() == 50000);
  CHECK(h.min() == v.front());
  CHECK(h.max() == v.back());
  for (const double q : {0.0, 0.01, 0.25, 0.5, 0.9, 0.99, 1.0}) {
    const auto rank = std::max<std::size_t>(1, std::size_t(std::ceil(q * double(v.size()))));
    const double exact = double(v[rank - 1]);
    INFO("q = " << q);
    CHECK(std::abs(double(h.quantile(q)) - exact) <= exact / 256.0);
  }
  LogHistogram small;
  for (std::int64_t x : {0, 3, 3, 7, 100}) small.add(x);
  CHECK(small.quantile(0.5) == 3);  // below 128 every value has its own bucket
  CHECK(small.quantile(1.0) == 100);
  CHECK(LogHistogram{}.quantile(0.5) == 0);
}
