#pragma once
// Bounded-memory quantiles of non-negative integers (latencies and ages in ns): log-linear
// buckets, 128 per octave, so a quantile is within 1/256 (relative) of the nearest-rank value;
// count, min and max are exact. Values below 128 are kept exactly. While every value added is the
// same (an ideal link's latency, say) it holds no bucket at all.
#include <cstdint>
#include <utility>
#include <vector>

namespace swarmsim::netem {

class LogHistogram {
 public:
  void add(std::int64_t v);  // negative values count as 0
  std::int64_t count() const { return count_; }
  std::int64_t min() const { return count_ ? min_ : 0; }  // 0 when empty
  std::int64_t max() const { return count_ ? max_ : 0; }
  // Nearest-rank q-quantile (smallest v with at least ceil(q n) values <= v), q in [0, 1];
  // the bucket's midpoint clamped to [min, max]. 0 when empty.
  std::int64_t quantile(double q) const;

 private:
  std::vector<std::pair<std::int32_t, std::int64_t>> buckets_;  // (bucket, count) sorted by bucket; empty while min_ == max_
  std::int64_t count_ = 0, min_ = 0, max_ = 0;
};

}  // namespace swarmsim::netem
