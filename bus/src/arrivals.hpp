#pragma once
// Reader::wait(timeout, at_least): wakes the reader's thread once, when enough samples are there, instead
// of on every sample (a wake-up is a context switch and two futex calls: the cost that matters here).
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <limits>
#include <mutex>

namespace swarmsim::bus::detail {

class ArrivalGate {
 public:
  // Vendor thread: n more samples arrived (an upper bound of what take() will return is fine).
  void add(std::size_t n = 1) {
    std::lock_guard lock(mu_);
    count_ += n;
    if (count_ >= want_) cv_.notify_one();
  }
  // Vendor thread: exactly this many samples are waiting to be taken.
  void set(std::size_t available) {
    std::lock_guard lock(mu_);
    count_ = available;
    if (count_ >= want_) cv_.notify_one();
  }
  // Reader thread, before it takes: what arrives from now on is counted afresh.
  void reset() {
    std::lock_guard lock(mu_);
    count_ = 0;
  }
  // Reader thread: true once at least `at_least` samples are counted, false after the timeout.
  bool wait(std::chrono::nanoseconds timeout, std::size_t at_least) {
    std::unique_lock lock(mu_);
    want_ = at_least;
    const bool enough = cv_.wait_for(lock, timeout, [&] { return count_ >= at_least; });
    want_ = std::numeric_limits<std::size_t>::max();
    return enough;
  }

 private:
  std::mutex mu_;
  std::condition_variable cv_;
  std::size_t count_ = 0;
  std::size_t want_ = std::numeric_limits<std::size_t>::max();  // nobody waits
};

}  // namespace swarmsim::bus::detail
