#pragma once
// Small statistics for sweep summaries.
#include <cstdint>
#include <vector>

namespace swarmsim::sweep {

struct Interval {
  double lo = 0.0, hi = 0.0;
};

// Wilson score interval for a binomial proportion with k successes in n > 0 trials; z = 1.96
// (two-sided 95 %) by default. Throws std::invalid_argument unless 0 <= k <= n, n > 0.
Interval wilson_interval(std::int64_t k, std::int64_t n, double z = 1.959963984540054);

// Median (mean of the two middle values for an even count); throws for an empty list.
double median(std::vector<double> v);

}  // namespace swarmsim::sweep
