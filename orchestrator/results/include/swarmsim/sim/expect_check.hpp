#pragma once
// A scenario's expectations (scenario/expect.hpp) checked against a run's metrics.json and
// links.json (docs/RESULTS.md): one result per expectation.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "swarmsim/sim/links_json.hpp"

#include "swarmsim/scenario/expect.hpp"

namespace swarmsim::sim {

struct ExpectCheck {
  std::string name;      // the key as in the file: "collision", "pairs[0]", "links[1]", ...
  bool ok = false;
  std::string expected;  // e.g. ">= 0.2757 m"
  std::string actual;    // e.g. "0.27573 m (pair 1-2 at t = 0 s)"
};

// `metrics` needs its verdict (verdict.hpp), as every backend writes it. A figure the results lack (a
// link that did not exist, no pair in a one-drone run) fails its check and says so.
std::vector<ExpectCheck> check_expectations(const Expectations& e, const nlohmann::json& metrics,
                                            const LinksJson& links);

// {"passed": bool, "checks": [{name, ok, expected, actual}, ...]}: metrics.json `expect`.
nlohmann::json expect_json(const std::vector<ExpectCheck>& checks);

}  // namespace swarmsim::sim
