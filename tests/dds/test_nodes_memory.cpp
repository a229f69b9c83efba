// The dds backend's nodes over the in-memory bus, in threads: the lockstep run equals inproc.
#include <catch2/catch.hpp>

#include <thread>

#include "swarmsim/agent/agent_node.hpp"
#include "swarmsim/core/exit_codes.hpp"
#include "swarmsim/dds/collector.hpp"
#include "swarmsim/plant/plant_node.hpp"
#include "swarmsim/sim/inproc.hpp"
#include "swarmsim/scenario/load.hpp"

using namespace swarmsim;

namespace {

Scenario thesis(const std::string& name) {
  return load_scenario_file(std::string(SWARMSIM_SOURCE_DIR) + "/scenarios/thesis/" + name + ".yaml");
}

sim::RunOutput run_threads(const Scenario& s, const std::string& partition) {
  bus::BusConfig cfg;
  cfg.vendor = bus::Vendor::memory;
  cfg.domain_id = 150;
  cfg.partition = partition;
  cfg.max_participants = node::bus_capacity(s);
  node::NodeOptions opt;
  opt.run_id = partition;
  opt.discovery_timeout = std::chrono::seconds(20);
  std::atomic<bool> stop{false};
  std::vector<std::thread> threads;
  std::vector<int> rc(s.drones.size() + 1, -1);
  auto plant_p = bus::make_participant(cfg);
  std::vector<std::unique_ptr<bus::Participant>> agents;
  for (const DroneSpec& d : s.drones)
    if (d.kind == DroneKind::flying) agents.push_back(bus::make_participant(cfg));
  threads.emplace_back([&] { rc[0] = plant::run_plant_node(s, *plant_p, opt, stop); });
  std::size_t a = 0;
  for (const DroneSpec& d : s.drones) {
    if (d.kind != DroneKind::flying) continue;
    bus::Participant* p = agents[a].get();
    threads.emplace_back([&, p, id = d.id, slot = a + 1] { rc[slot] = agent::run_agent_node(s, id, *p, opt, stop); });
    ++a;
  }
  auto coll_p = bus::make_participant(cfg);
  dds::CollectorOptions co;
  co.node = opt;
  sim::RunOutput out;
  try {
    out = dds::run_collector(s, *coll_p, co, stop);
  } catch (...) {
    stop = true;
    for (auto& t : threads) t.join();
    throw;
  }
  for (auto& t : threads) t.join();
  for (std::size_t i = 0; i < a + 1; ++i) CHECK(rc[i] == kExitOk);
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
