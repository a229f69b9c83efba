#pragma once
// A fixed team of threads for the phases of an inproc tick. run(count, fn) calls fn(begin, end, member)
// on contiguous disjoint ranges that cover [0, count), one per member (the caller is member 0), and
// returns once all are done. Which thread runs a range never changes a result: every item of a
// phase writes only its own slots.
#include <atomic>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

namespace swarmsim::sim {

class ThreadTeam {
 public:
  using Job = std::function<void(std::size_t, std::size_t, std::size_t)>;

  explicit ThreadTeam(int threads) {
    for (int m = 1; m < threads; ++m) workers_.emplace_back([this, m] { work(m); });
  }
  ~ThreadTeam() {
    quit_.store(true);
    generation_.fetch_add(1);
    generation_.notify_all();
    for (auto& w : workers_) w.join();
  }
  ThreadTeam(const ThreadTeam&) = delete;
  ThreadTeam& operator=(const ThreadTeam&) = delete;

  int size() const { return static_cast<int>(workers_.size()) + 1; }

  void run(std::size_t count, const Job& fn) {
    if (workers_.empty() || count < 2) {
      fn(0, count, 0);
      return;
    }
    job_ = &fn;
    count_ = count;
    done_.store(0);
    generation_.fetch_add(1, std::memory_order_release);
    generation_.notify_all();
    chunk(0);
    const int others = static_cast<int>(workers_.size());
    for (int spin = 0; done_.load(std::memory_order_acquire) < others; ++spin) {
      if (spin < kSpins) continue;
      const int d = done_.load(std::memory_order_acquire);
      if (d < others) done_.wait(d);
    }
    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
  }

 private:
  static constexpr int kSpins = 4000;  // a short phase ends before a futex wake-up would

  void chunk(int m) {
    const std::size_t n = static_cast<std::size_t>(size());
    const std::size_t begin = count_ * static_cast<std::size_t>(m) / n, end = count_ * static_cast<std::size_t>(m + 1) / n;
    if (begin < end) (*job_)(begin, end, static_cast<std::size_t>(m));
  }

  void work(int m) {
    std::uint64_t seen = 0;
    for (;;) {
      std::uint64_t g = generation_.load(std::memory_order_acquire);
      for (int spin = 0; g == seen; ++spin) {
        if (spin >= kSpins) generation_.wait(g);
        g = generation_.load(std::memory_order_acquire);
      }
      seen = g;
      if (quit_.load()) return;
      try {
        chunk(m);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(error_mutex_);
        if (!error_) error_ = std::current_exception();  // one is enough; the caller rethrows it
      }
      done_.fetch_add(1, std::memory_order_acq_rel);
      done_.notify_one();
    }
  }

  std::vector<std::thread> workers_;
  std::atomic<std::uint64_t> generation_{0};
  std::atomic<int> done_{0};
  std::atomic<bool> quit_{false};
  const Job* job_ = nullptr;
  std::size_t count_ = 0;
  std::mutex error_mutex_;
  std::exception_ptr error_;
};

}  // namespace swarmsim::sim
