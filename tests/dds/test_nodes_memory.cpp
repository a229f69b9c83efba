// The dds backend's nodes over the in-memory bus, in threads: the lockstep run equals inproc.
#include <catch2/catch.hpp>

#include "memory_run.hpp"
#include "swarmsim/core/exit_codes.hpp"
#include "swarmsim/sim/inproc.hpp"
#include "swarmsim/scenario/load.hpp"

using namespace swarmsim;

namespace {

Scenario thesis(const std::string& name) {
  return load_scenario_file(std::string(SWARMSIM_SOURCE_DIR) + "/scenarios/thesis/" + name + ".yaml");
}

sim::RunOutput run_threads(const Scenario& s, const std::string& partition) {
  std::vector<int> rc;
  sim::RunOutput out = dds::test::run_memory_bus(s, s, partition, 150, rc);
  for (int r : rc) CHECK(r == kExitOk);
  return out;
}

}  // namespace

TEST_CASE("lockstep over the memory bus equals inproc to the bit", "[dds]") {
  for (const char* name : {"crossing-k5-0.5", "virtual-k5-1", "swap8-kavoid"}) {
    Scenario s = thesis(name);
    s.duration_s = 2.0;
    const sim::RunOutput ref = sim::run_inproc(s);
    const sim::RunOutput got = run_threads(s, std::string("mem-") + name);
    INFO(name);
    CHECK(got.trajectories_csv == ref.trajectories_csv);
    CHECK(got.links.dump() == ref.links.dump());
    CHECK(got.metrics["min_distance"].dump() == ref.metrics["min_distance"].dump());
  }
}
