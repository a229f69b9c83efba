#include "swarmsim/netem/log_histogram.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

namespace swarmsim::netem {

namespace {
constexpr int kSubBits = 7;  // 128 sub-buckets per octave
constexpr std::int64_t kSub = std::int64_t(1) << kSubBits;

std::int32_t bucket_of(std::int64_t v) {
  if (v < kSub) return std::int32_t(v);
  const int e = std::bit_width(std::uint64_t(v)) - 1;  // 2^e <= v < 2^(e+1), e >= kSubBits
  const std::int64_t sub = (v >> (e - kSubBits)) - kSub;
  return std::int32_t(kSub + (e - kSubBits) * kSub + sub);
}

// Midpoint of a bucket: [lo, lo + width).
std::int64_t midpoint_of(std::int32_t b) {
  if (b < kSub) return b;
  const int e = int((b - kSub) / kSub) + kSubBits;
  const std::int64_t sub = (b - kSub) % kSub;
  const std::int64_t width = std::int64_t(1) << (e - kSubBits);
  const std::int64_t lo = (kSub + sub) * width;
  return lo + width / 2;
}
}  // namespace

void LogHistogram::add(std::int64_t v) {
  v = std::max<std::int64_t>(v, 0);
  if (count_ == 0 || (buckets_.empty() && v == min_)) {  // one value so far: no bucket needed
    min_ = max_ = v;
    ++count_;
    return;
  }
  if (buckets_.empty()) {
    buckets_.reserve(32);  // a jittered delay spans a few dozen buckets: grown once, not tick by tick
    buckets_.emplace_back(bucket_of(min_), count_);
  }
  const std::int32_t b = bucket_of(v);
  auto it = std::lower_bound(buckets_.begin(), buckets_.end(), b,
                             [](const std::pair<std::int32_t, std::int64_t>& e, std::int32_t k) { return e.first < k; });
  if (it != buckets_.end() && it->first == b) ++it->second;
  else buckets_.insert(it, {b, 1});
  min_ = std::min(min_, v);
  max_ = count_ ? std::max(max_, v) : v;
  ++count_;
}

std::int64_t LogHistogram::quantile(double q) const {
  if (count_ == 0) return 0;
  if (buckets_.empty()) return min_;  // every value equal: the bucket's midpoint clamped to [min, max]
  const auto rank = std::max<std::int64_t>(1, std::int64_t(std::ceil(std::clamp(q, 0.0, 1.0) * double(count_))));
  std::int64_t seen = 0;
  for (const auto& [b, n] : buckets_) {
    seen += n;
    if (seen >= rank) return std::clamp(midpoint_of(b), min_, max_);
  }
  return max_;
}

}  // namespace swarmsim::netem
