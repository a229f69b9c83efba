#pragma once
// Discovery helpers: bounded waits on matched counts and on first samples (never a fixed sleep).
#include <chrono>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "swarmsim/bus/bus.hpp"

namespace swarmsim::bus {

// Waits until matched() >= count on every endpoint, or the timeout passes. True if all reached it.
bool wait_matched(const std::vector<const Endpoint*>& endpoints, int count, std::chrono::nanoseconds timeout);

// "[2, 3, 1]": the endpoints' current matched counts, for error messages.
std::string matched_counts(const std::vector<const Endpoint*>& endpoints);

// Takes from reader into out until a sample from every id in ids has been seen (ids already present in
// out count), or the timeout passes. Returns the ids still missing (empty on success).
template <class T>
std::set<std::int32_t> wait_for_ids(Reader<T>& reader, const std::set<std::int32_t>& ids, std::vector<T>& out,
                                    std::chrono::nanoseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::set<std::int32_t> missing = ids;
  std::size_t scanned = 0;
  for (;;) {
    reader.take(out);
    for (; scanned < out.size(); ++scanned) missing.erase(out[scanned].id);
    const auto now = std::chrono::steady_clock::now();
    if (missing.empty() || now >= deadline) return missing;
    reader.wait(deadline - now);
  }
}

}  // namespace swarmsim::bus
