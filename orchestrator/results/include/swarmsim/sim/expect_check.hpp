#pragma once
// A scenario's expectations (scenario/expect.hpp) checked against a run's metrics.json (its verdict)
// and links.json (docs/RESULTS.md): one result per expectation.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "swarmsim/sim/links_json.hpp"

#include "swarmsim/scenario/scenario.hpp"

namespace swarmsim::sim {

struct ExpectCheck {
  std::string name;      // the key as in the file: "collision", "pairs[0]", "links[1]", "first_reach_at_most.x", ...
  bool ok = false;
  std::string expected;  // e.g. ">= 0.2757 m"
  std::string actual;    // e.g. "0.27573 m (pair 1-2 at t = 0 s)"
};

// s.expect against the results of a run of `s`: `metrics` as `swarm run` writes it (its verdict read by
// verdict_from_json; without one, a single failed check says so). A figure the results lack or that is
// not finite (null in the file) fails its check and says so, in memory as in the written file; so does a
// distance bound when a drone's state went non-finite, an empty link statistic, and a directed link
// between flying drones that links.json lacks. Unless `whole` or `status` is given, a run that is not
// whole fails (check "whole").
std::vector<ExpectCheck> check_expectations(const Scenario& s, const nlohmann::json& metrics, const LinksJson& links);

// {"passed": bool, "checks": [{name, ok, expected, actual}, ...]}: metrics.json `expect`.
nlohmann::json expect_json(const std::vector<ExpectCheck>& checks);

}  // namespace swarmsim::sim
