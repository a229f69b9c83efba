// docs/FAULTS.md, Policy: the other agents "from then on read that neighbour as its last sample (whatever
// the link's `stale` policy says: the drone is still there, so it stays a neighbour to avoid)". Checked at
// the agent's Inbox (agent/include/swarmsim/agent/inbox.hpp), the part of the agent step the dds agent
// loop calls (mark_lost) when it declares a neighbour lost: after mark_lost, a neighbour whose samples
// stopped reads as the last sample read, under stale `zero` and `predict` alike, while a neighbour that
// is silent but not lost reads as its stale policy defines it (docs/NETEM.md: zero -> p_e = v_e = 0;
// predict -> p_e + v_e * age). No DDS: no domain.
#include <catch2/catch.hpp>

#include "swarmsim/agent/inbox.hpp"
#include "swarmsim/scenario/load.hpp"

using namespace swarmsim;

namespace {

std::string trio(const std::string& stale) {
  return R"(name: lost-neighbour
duration: 1
formation: {rho_f: [0, 0, -1.5]}
drones:
  - {id: 1, reference: [0.6, 0, 0], start: {position: [0.6, 0, 0]}}
  - {id: 2, reference: [-0.3, 0.5, 0], start: {position: [-0.3, 0.5, 0]}}
  - {id: 3, reference: [-0.3, -0.5, 0], start: {position: [-0.3, -0.5, 0]}}
links:
  default: {mode: best_effort, delay: 0, stale: )" +
         stale + "}\n";
}

// A distinct sample per sender and tick.
ErrorState sample(DroneId from, std::int64_t k) {
  ErrorState e;
  e.id = from;
  e.p_e_F = Vec3(0.01 * k + from, -0.02 * k, 0.5 + 0.001 * k);
  e.v_e_F = Vec3(0.1 * from, 0.03 * k, -0.2);
  return e;
}

}  // namespace

TEST_CASE("a lost neighbour is read as its last sample, whatever the link's stale policy", "[agent][faults]") {
  for (const std::string stale : {"zero", "predict", "hold"}) {
    INFO("stale: " << stale);
    const Scenario s = load_scenario_string(trio(stale), "lost-neighbour.yaml");
    agent::Inbox inbox(s, 0);  // receiver: drone 1; views in scenario order without it: 2, 3
    constexpr double tick = 0.005;
    constexpr std::int64_t kLast = 40;  // both neighbours send ticks 0..40, then fall silent
    for (std::int64_t k = 0; k <= kLast; ++k) {
      const double t = k * tick;
      inbox.deliver(2, sample(2, k), k, t);
      inbox.deliver(3, sample(3, k), k, t);
      const auto& v = inbox.read(t);
      REQUIRE(v.size() == 2);
      // Ideal delay: what was sent this tick is read this tick, bit for bit.
      CHECK(v[0].id == 2);
      CHECK(v[1].id == 3);
      CHECK(v[0].p_je_F == sample(2, k).p_e_F);
      CHECK(v[1].v_je_F == sample(3, k).v_e_F);
    }
    inbox.mark_lost(2);  // drone 2's agent is declared lost; drone 3's is merely silent
    const ErrorState last2 = sample(2, kLast), last3 = sample(3, kLast);
    for (std::int64_t k = kLast + 1; k <= kLast + 100; ++k) {
      const double t = k * tick;
      const auto& v = inbox.read(t);
      INFO("tick " << k);
      // The lost neighbour: its last sample, exactly, for as long as it stays lost.
      CHECK(v[0].p_je_F == last2.p_e_F);
      CHECK(v[0].v_je_F == last2.v_e_F);
      // The silent neighbour that is not lost: the stale policy (docs/NETEM.md, "What the receiver reads").
      const double age = (k - kLast) * tick;
      if (stale == "zero") {
        CHECK(v[1].p_je_F == Vec3::Zero());
        CHECK(v[1].v_je_F == Vec3::Zero());
      } else if (stale == "predict") {
        CHECK((v[1].p_je_F - (last3.p_e_F + last3.v_e_F * age)).norm() < 1e-9);
        CHECK(v[1].v_je_F == last3.v_e_F);
      } else {
        CHECK(v[1].p_je_F == last3.p_e_F);
        CHECK(v[1].v_je_F == last3.v_e_F);
      }
    }
  }
}
