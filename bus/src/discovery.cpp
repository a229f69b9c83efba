#include "swarmsim/bus/discovery.hpp"

#include <thread>

namespace swarmsim::bus {

bool wait_matched(const std::vector<const Endpoint*>& endpoints, int count, std::chrono::nanoseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    bool all = true;
    for (const Endpoint* e : endpoints) all = all && e->matched() >= count;
    if (all) return true;
    if (std::chrono::steady_clock::now() >= deadline) return false;
    // Matching is reported by the vendor's discovery thread; poll it at 1 ms until the deadline.
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

std::string matched_counts(const std::vector<const Endpoint*>& endpoints) {
  std::string s = "[";
  for (std::size_t i = 0; i < endpoints.size(); ++i) {
    if (i) s += ", ";
    s += std::to_string(endpoints[i]->matched());
  }
  return s + "]";
}

}  // namespace swarmsim::bus
