#pragma once
// What a run produced, whichever backend ran it: the files of results/<run-id>/ (docs/RESULTS.md).
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "swarmsim/sim/links_json.hpp"

namespace swarmsim::sim {

// trajectories.csv and link_record.csv are not here: they are streamed as the run goes into a
// TrajectorySink (trajectory_csv.hpp) and a LinkRecorder (link_record.hpp).
struct RunOutput {
  nlohmann::json metrics;
  LinksJson links;             // links.json
};

// A run that could not go on (dds: the plant died): `partial` holds every tick recorded before, and
// metrics that say so; the caller writes it whole, marked failed, and exits non-zero.
struct RunFailed : std::runtime_error {
  RunFailed(const std::string& why, RunOutput recorded) : std::runtime_error(why), partial(std::move(recorded)) {}
  RunOutput partial;
};

struct Interrupted : std::runtime_error {
  Interrupted() : std::runtime_error("run interrupted") {}
};

}  // namespace swarmsim::sim
