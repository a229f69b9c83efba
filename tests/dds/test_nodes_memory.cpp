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

sim::RunOutput run_threads(const Scenario& s, const std::string& partition, sim::TrajectorySink& traj) {
  std::vector<int> rc;
  sim::RunOutput out = dds::test::run_memory_bus(s, s, partition, 150, rc, &traj);
  for (int r : rc) CHECK(r == kExitOk);
  return out;
}

}  // namespace

TEST_CASE("lockstep over the memory bus equals inproc to the bit", "[dds]") {
  for (const char* name : {"crossing-k5-0.5", "virtual-k5-1", "swap8-kavoid"}) {
    Scenario s = thesis(name);
    s.duration_s = 2.0;
    sim::TrajectorySink ref_traj, got_traj;
    const sim::RunOutput ref = sim::run_inproc(s, {.trajectories = &ref_traj, .stop = nullptr, .on_frame = {}});
    const sim::RunOutput got = run_threads(s, std::string("mem-") + name, got_traj);
    INFO(name);
    REQUIRE(ref_traj.text().size() > std::string(sim::trajectory_csv_header()).size());
    CHECK(got_traj.text() == ref_traj.text());
    CHECK(got.links.json().dump() == ref.links.json().dump());
    CHECK(got.metrics["min_distance"].dump() == ref.metrics["min_distance"].dump());
  }
}
