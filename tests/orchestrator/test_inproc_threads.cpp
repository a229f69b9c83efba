// The inproc backend at scale: links shared by their receivers read exactly as links of their own,
// results independent of the thread count, and ticks that allocate nothing once running.
#include <catch2/catch.hpp>

#include <atomic>
#include <cstdlib>
#include <new>

#include "swarmsim/agent/inbox.hpp"
#include "swarmsim/scenario/load.hpp"
#include "swarmsim/scenario/setup.hpp"
#include "swarmsim/sim/inproc.hpp"
#include "swarmsim/sim/trajectory_csv.hpp"

using namespace swarmsim;

// Every allocation of this test executable, counted (for the allocation-free tick).
namespace {
std::atomic<std::int64_t> g_allocations{0};
}
void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
// GCC 12 sees the free() of a replaced operator delete inlined after a new it does not know is this
// one's malloc() (-Wmismatched-new-delete): the pair is matched here by construction.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace {

Scenario file(const std::string& path) { return load_scenario_file(std::string(SWARMSIM_SOURCE_DIR) + "/" + path); }

// Six drones swapping on a circle; the default link deterministic (delay, quantisation), overrides of
// every kind: random ones (udp, tcp with loss, backlog) and deterministic ones (ideal, dropouts).
Scenario mixed_links() {
  std::string y = "name: mixed\nduration: 1.5\nformation: {rho_f: [0, 0, -1.5]}\n"
                  "defaults:\n  gains: {kp: 3, kv: 1, k_avoid: 0.3}\ndrones:\n";
  for (int i = 0; i < 6; ++i) {
    const double a = 2 * 3.14159265358979323846 * i / 6;
    y += "  - {id: " + std::to_string(i + 1) + ", reference: [" + std::to_string(-std::cos(a)) + ", " +
         std::to_string(-std::sin(a)) + ", 0], start: {position: [" + std::to_string(std::cos(a)) + ", " +
         std::to_string(std::sin(a)) + ", 0]}}\n";
  }
  y += "  - {id: 7, kind: virtual, reference: [0, 0, 0.5]}\n";
  y += "links:\n  default: {preset: ideal, delay: 0.01, quantisation: {p_lsb: 0.001, v_lsb: 0.001}}\n"
       "  overrides:\n"
       "    - {from: 1, to: 2, preset: thesis-udp}\n"
       "    - {from: 2, to: 1, preset: thesis-tcp, delay: 0.4, loss: 0.05}\n"
       "    - {from: 3, to: 1, delay: 0.3}\n"
       "    - {from: 4, to: 5, preset: ideal}\n"
       "    - {from: 5, to: 4, dropouts: [{at: 0.5, duration: 0.3}]}\n"
       "    - {from: 6, to: 2, preset: thesis-tcp-backlog}\n";
  return load_scenario_string(y, "mixed");
}

// Sender j's made-up error state of tick k (any values: both sides of a comparison get the same).
ErrorState sample_of(const Scenario& s, std::size_t j, std::int64_t k) {
  ErrorState e;
  e.id = s.drones[j].id;
  e.p_e_F = Vec3(std::sin(0.01 * k + j), 0.1 * j, -0.02 * k);
  e.v_e_F = Vec3(0.3, std::cos(0.02 * k), 0.0);
  return e;
}

struct Run {
  std::string csv, metrics, links;
};
Run run(const Scenario& s, int threads) {
  sim::TrajectorySink traj;
  sim::InprocOptions o;
  o.trajectories = &traj;
  o.threads = threads;
  sim::RunOutput out = sim::run_inproc(s, o);
  out.metrics.erase("wall_time_s");
  out.metrics.erase("realtime_factor");
  return {traj.text(), out.metrics.dump(), out.links.json().dump()};
}

}  // namespace

TEST_CASE("a shared link reads, and reports, exactly as the receiver's own link would", "[sim]") {
  // Independent of the inproc loop: two sets of inboxes fed the same samples, one with SharedLinks.
  const Scenario s = mixed_links();
  const auto flying = flying_indices(s);
  agent::SharedLinks shared(s);
  std::vector<std::optional<agent::Inbox>> own(s.drones.size()), with(s.drones.size());
  for (std::size_t i : flying) {
    own[i].emplace(s, i);
    with[i].emplace(s, i, &shared);
  }
  int shared_links = 0;
  for (std::size_t i : flying)
    for (std::size_t j : flying) shared_links += j != i && with[i]->shares_from(j);
  CHECK(shared_links == 30 - 3);  // all but 1 -> 2, 2 -> 1, 6 -> 2: thesis presets (jitter, losses, random dropouts)
  for (std::int64_t k = 0; k < 300; ++k) {
    const double t = tick_time(s, k);
    for (std::size_t j : flying) {
      ErrorState e = sample_of(s, j, k);
      if (k == 100 && j == 2) e.v_e_F.x() = std::nan("");  // refused by every link from drone 3
      shared.send(j, e, k, t);
      for (std::size_t i : flying)
        if (i != j) {
          own[i]->deliver(e.id, e, k, t);
          if (!with[i]->shares_from(j)) with[i]->deliver_from(j, e, k, t);
        }
    }
    if (k == 150)
      for (std::size_t i : flying)
        if (i != 3) {
          own[i]->mark_lost(s.drones[3].id);
          with[i]->mark_lost(s.drones[3].id);
        }
    shared.read(t);
    for (std::size_t i : flying) {
      const auto& a = own[i]->read(t);
      const auto& b = with[i]->read(t);
      REQUIRE(a.size() == b.size());
      for (std::size_t m = 0; m < a.size(); ++m) {
        REQUIRE(a[m].p_je_F == b[m].p_je_F);
        REQUIRE(a[m].v_je_F == b[m].v_je_F);
      }
    }
  }
  for (std::size_t i : flying) CHECK(own[i]->stats_json().dump() == with[i]->stats_json().dump());
}

TEST_CASE("a receiver whose links are all shared reads the shared views as its own views, field by field", "[sim]") {
  // Inbox::shared_views (what AgentStep hands the law then) against Inbox::read of the same inbox,
  // with a virtual drone (p_je = v_je = 0 forever) and receivers first, inside and last in the list.
  for (const char* path : {"scenarios/thesis/swap8-kavoid.yaml", "scenarios/experiment/virtual-k5-1.yaml"}) {
    INFO(path);
    const Scenario s = file(path);
    const auto flying = flying_indices(s);
    agent::SharedLinks shared(s);
    std::vector<std::optional<agent::Inbox>> inbox(s.drones.size());
    for (std::size_t i : flying) inbox[i].emplace(s, i, &shared);
    for (std::int64_t k = 0; k < 50; ++k) {
      const double t = tick_time(s, k);
      for (std::size_t j : flying) {
        shared.send(j, sample_of(s, j, k), k, t);
      }
      shared.read(t);
      for (std::size_t i : flying) {
        REQUIRE(inbox[i]->reads_shared_only());
        const agent::Neighbours b = inbox[i]->shared_views();
        const auto& a = inbox[i]->read(t);
        REQUIRE(a.size() == b.size());
        for (std::size_t m = 0; m < a.size(); ++m) {
          REQUIRE(a[m].id == b[m].id);
          REQUIRE(a[m].p_jr_F == b[m].p_jr_F);
          REQUIRE(a[m].p_je_F == b[m].p_je_F);
          REQUIRE(a[m].v_je_F == b[m].v_je_F);
          REQUIRE(a[m].p_jr_dot_F == b[m].p_jr_dot_F);
        }
      }
    }
  }
}

TEST_CASE("inproc results are the same for every thread count", "[sim]") {
  Scenario swap = file("scenarios/thesis/swap8-kavoid.yaml");
  swap.duration_s = 1.0;
  Scenario udp = file("scenarios/stress/crossing-udp-k5-0.5.yaml");
  udp.duration_s = 1.0;
  Scenario full = swap;
  full.feedforward = Feedforward::full;
  for (const Scenario& s : {swap, udp, full, mixed_links()}) {
    INFO(s.name << (s.feedforward == Feedforward::full ? " (full feedforward)" : ""));
    const Run one = run(s, 1);
    REQUIRE(one.csv.size() > 1000);
    for (int threads : {2, 3}) {  // 3: ranges of unequal length
      INFO(threads << " threads");
      const Run many = run(s, threads);
      CHECK(many.csv == one.csv);
      CHECK(many.metrics == one.metrics);
      CHECK(many.links == one.links);
    }
  }
}

TEST_CASE("an inproc tick allocates nothing once the run is going, but for a new event", "[sim]") {
  // Ideal links, and links with a delay (50 ms: 10 samples in flight) and quantisation. (A link with
  // random outages grows its queue in each longer outage: amortised growth, not per tick.)
  Scenario ideal = file("scenarios/thesis/swap8-kavoid.yaml");
  ideal.duration_s = 1.0;
  Scenario delayed = ideal;
  delayed.links.default_link.delay_s = 0.05;
  delayed.links.default_link.quant = {0.001, 0.001};
  for (const Scenario& s : {ideal, delayed}) {
    for (int threads : {1, 2}) {
      INFO((&s == &ideal ? "ideal" : "delayed") << ", " << threads << " threads");
      std::vector<std::int64_t> at;  // allocations so far, at each frame
      sim::InprocOptions o;
      o.threads = threads;
      o.on_frame = [&](const sim::TickFrame&) { at.push_back(g_allocations.load()); };
      at.reserve(static_cast<std::size_t>(tick_count(s)) + 1);
      const sim::RunOutput out = sim::run_inproc(s, o);
      REQUIRE(at.size() == static_cast<std::size_t>(tick_count(s)));
      // After the first 100 ticks a tick allocates only to record an episode that starts on it (a
      // sanity event or a collision: the growth of their vector, one allocation at most).
      const double t100 = tick_time(s, 100);
      std::int64_t episodes = 0;
      for (const auto& e : out.metrics["sanity"]["events"]) episodes += e["t"].get<double>() > t100 - tick_s(s);
      for (const auto& c : out.metrics["collisions"]) episodes += c["t"].get<double>() > t100;
      std::int64_t allocating_ticks = 0;
      for (std::size_t k = 101; k < at.size(); ++k) allocating_ticks += at[k] != at[k - 1];
      CHECK(allocating_ticks <= episodes);
      CHECK(at.back() - at[100] <= episodes);
    }
  }
}
