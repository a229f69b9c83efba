#pragma once
// `--set KEY=VALUE` of swarm check, run, sweep, margin and test: KEY is a sweep key (keys.hpp: kp,
// k_avoid, delay, links[1to2].loss, duration, ...; VALUE a number) or any key path of the scenario
// file (seed, feedforward, links.default, faults.lease, drones[0].start.position, ...; VALUE YAML),
// set in the document before it is read (scenario/overrides.hpp).
#include <string>
#include <string_view>
#include <vector>

#include "swarmsim/scenario/scenario.hpp"

namespace swarmsim::sweep {

struct SetArg {
  std::string key, value;
  // "KEY=VALUE" for a message: one line (control bytes escaped), key and value each cut after 200
  // bytes with their length.
  std::string text() const;
};

// "KEY=VALUE" -> SetArg; throws SweepError("--set", ...) without '=' or with an empty key.
SetArg parse_set(std::string_view arg);

// Loads `file` with the sets applied: the path keys to the document, then the sweep keys (per-link
// ones last), then validate_run(). Throws ScenarioError if the file itself is invalid (exit 2), and
// SweepError with key "--set KEY=VALUE" naming the set that is bad (unknown key, a value of the
// wrong type or out of bounds, a key given twice; when the sets together fail, each is tried alone to
// name the bad one) (exit 3).
Scenario load_with_sets(const std::string& file, const std::vector<std::string>& sets);

}  // namespace swarmsim::sweep
