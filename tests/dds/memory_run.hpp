#pragma once
// A lockstep dds run over the in-memory bus: the plant, every agent and the collector as threads of
// this process. `collector_s` is what the orchestrator runs, `nodes_s` what the plant and the agents
// run (launcher.cpp hands them the scenario file it writes; tests may pass the same scenario twice).
// rc: the exit codes of the plant, then of each agent in scenario order. traj: the collector's rows;
// link_record: where the collector records the links it replays (null: not recorded).
#include <atomic>
#include <chrono>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "swarmsim/agent/agent_node.hpp"
#include "swarmsim/dds/collector.hpp"
#include "swarmsim/sim/verdict.hpp"
#include "swarmsim/plant/plant_node.hpp"
#include "swarmsim/scenario/setup.hpp"

namespace swarmsim::dds::test {

inline sim::RunOutput run_memory_bus(const Scenario& collector_s, const Scenario& nodes_s, const std::string& partition,
                                     int domain, std::vector<int>& rc, sim::TrajectorySink* traj = nullptr,
                                     sim::LinkRecorder* link_record = nullptr) {
  bus::BusConfig cfg;
  cfg.vendor = bus::Vendor::memory;
  cfg.domain_id = domain;
  cfg.partition = partition;
  cfg.max_participants = node::bus_capacity(collector_s);
  node::NodeOptions opt;
  opt.run_id = partition;
  opt.discovery_timeout = std::chrono::seconds(30);
  opt.tick_timeout = std::chrono::seconds(30);
  std::atomic<bool> stop{false};
  std::vector<std::thread> threads;
  rc.assign(static_cast<std::size_t>(flying_count(nodes_s)) + 1, -1);
  auto plant_p = bus::make_participant(cfg);
  std::vector<std::unique_ptr<bus::Participant>> agents;
  for (std::size_t i = 0; i < flying_indices(nodes_s).size(); ++i) agents.push_back(bus::make_participant(cfg));
  auto coll_p = bus::make_participant(cfg);
  threads.emplace_back([&] { rc[0] = plant::run_plant_node(nodes_s, *plant_p, opt, stop); });
  std::size_t a = 0;
  for (std::size_t i : flying_indices(nodes_s)) {
    bus::Participant* p = agents[a].get();
    threads.emplace_back([&, p, id = nodes_s.drones[i].id, slot = a + 1] {
      rc[slot] = agent::run_agent_node(nodes_s, id, *p, opt, stop);
    });
    ++a;
  }
  CollectorOptions co;
  co.node = opt;
  co.trajectories = traj;
  co.link_record = link_record;
  sim::RunOutput out;
  try {
    out = run_collector(collector_s, *coll_p, co, stop);
  } catch (...) {
    stop = true;
    for (auto& t : threads) t.join();
    throw;
  }
  for (auto& t : threads) t.join();
  sim::add_verdict(out.metrics, collector_s);  // as the launcher judges a run of the processes
  return out;
}

}  // namespace swarmsim::dds::test
