#include "swarmsim/sim/inproc.hpp"

#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <optional>

#include "swarmsim/agent/agent_step.hpp"
#include "swarmsim/core/so3.hpp"
#include "swarmsim/plant/dynamics.hpp"
#include "swarmsim/plant/plant_step.hpp"
#include "swarmsim/scenario/setup.hpp"
#include "swarmsim/sim/link_record.hpp"
#include "swarmsim/sim/metrics.hpp"

namespace swarmsim::sim {

namespace {

// Full information (Feedforward::full): true neighbour errors and their true rates.
void full_information(const Scenario& s, const Formation& F, const TickFrame& frame,
                      const std::vector<double>& thrust, std::size_t i,
                      std::vector<agent::NeighbourView>& views, std::vector<agent::NeighbourRates>& rates) {
  views.clear();
  rates.clear();
  const Mat3 R_f = F.R_f(frame.t);
  const Mat3 Sf = skew(F.omega_f_F);
  for (std::size_t j = 0; j < s.drones.size(); ++j) {
    if (j == i) continue;
    const DroneSpec& d = s.drones[j];
    const DroneTick& dj = frame.drones[j];
    agent::NeighbourView v{d.id, d.p_r_F, dj.e.p_e_F, dj.e.v_e_F};
    agent::NeighbourRates r;
    if (!dj.is_virtual) {
      const Vec3 a_W = plant::derivative(dj.x, Command{thrust[j], Vec3::Zero()}, d.body).v_dot;
      r.p_je_dot = -Sf * v.p_je_F + v.v_je_F;                                        // (3.88a)
      r.v_je_dot = -Sf * v.v_je_F + R_f.transpose() * (R_f * Sf * Sf * d.p_r_F - a_W);  // (3.88b)
    }
    views.push_back(v);
    rates.push_back(r);
  }
}

}  // namespace

// The tick protocol of docs/ARCHITECTURE.md in one process: the same agent and plant steps as the
// swarm-agent and swarm-plant processes, composed in the order the lockstep messages impose.
RunOutput run_inproc(const Scenario& s, const InprocOptions& opt) {
  const auto wall0 = std::chrono::steady_clock::now();
  const std::size_t n = s.drones.size();
  const std::int64_t K = tick_count(s);
  const Formation F = formation_of(s);
  const std::vector<std::size_t> flying = flying_indices(s);

  std::vector<std::optional<agent::AgentStep>> agents(n);  // one per flying drone
  for (std::size_t i : flying) agents[i].emplace(s, i);
  plant::PlantStep plant(s);
  TickFrame frame = empty_frame(s);
  std::vector<std::optional<Command>> answers(n);

  MetricsAccumulator metrics(s);
  RunOutput out;
  const bool full = s.feedforward == Feedforward::full;
  std::vector<double> thrust(n, 0.0);
  std::vector<agent::NeighbourView> views;
  std::vector<agent::NeighbourRates> rates;
  std::optional<LinkRecorder> link_record;
  if (opt.link_record) link_record.emplace();

  for (std::int64_t k = 0; k < K; ++k) {
    if (opt.stop && opt.stop->load(std::memory_order_relaxed)) throw Interrupted();
    const double t = tick_time(s, k);
    frame.k = k;
    frame.t = t;
    for (std::size_t j = 0; j < n; ++j)
      frame.drones[j].x = agents[j] ? plant.state(j) : virtual_drone_state(s, s.drones[j], t);
    // 1. Every agent publishes its error state (3.81); every flying neighbour's link carries it.
    for (std::size_t j : flying) {
      DroneTick& dj = frame.drones[j];
      dj.e = agents[j]->error_state(dj.x, t);
      for (std::size_t i : flying)
        if (i != j) agents[i]->receive(dj.id, dj.e, k, t);
    }
    // 2. Every agent reads its neighbours and computes its command.
    if (full) {
      for (std::size_t i : flying) {
        full_information(s, F, frame, thrust, i, views, rates);  // rates unused by the preview
        thrust[i] = agents[i]->controller().thrust_preview(frame.drones[i].x, views, t);
      }
    }
    for (std::size_t i : flying) {
      agent::ControlOutput c;
      if (full) {
        full_information(s, F, frame, thrust, i, views, rates);
        c = agents[i]->controller().update(frame.drones[i].x, views, t, rates);
      } else {
        c = agents[i]->command(frame.drones[i].x, t, t);
      }
      answers[i] = c.command;
      frame.drones[i].status = c.status;
      if (link_record && !full) link_record->add(k, t, agents[i]->inbox());
    }
    // 3. The plant integrates [t, t + tick) with the commands (actuator policy in the plant step).
    plant.step(t, answers);
    for (std::size_t i : flying) frame.drones[i].u = plant.applied(i);
    metrics.add(frame);
    if (opt.trajectories) opt.trajectories->add(frame);
    if (opt.on_frame) opt.on_frame(frame);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  out.metrics = metrics.finish(wall);
  out.metrics["backend"] = "inproc";
  out.links = nlohmann::json::array();
  for (std::size_t i : flying)
    for (auto& l : agents[i]->link_stats()) out.links.push_back(l);
  if (link_record) out.link_record = link_record->csv();
  return out;
}

namespace {
std::uint64_t heap_in_use() {
  const struct mallinfo2 m = ::mallinfo2();  // glibc: every arena, plus mmapped blocks
  return m.uordblks + m.hblkhd;
}

// Peak heap growth while running the first m flying drones of s for at most 400 ticks.
double heap_of_first_flying(const Scenario& s, std::size_t m) {
  Scenario sub = s;
  sub.drones.clear();
  for (const DroneSpec& d : s.drones)
    if (d.kind == DroneKind::flying && sub.drones.size() < m) sub.drones.push_back(d);
  sub.duration_s = std::min<double>(static_cast<double>(tick_count(s)), 400.0) * tick_s(s);
  const std::uint64_t before = heap_in_use();
  std::uint64_t peak = before;
  InprocOptions o;
  o.on_frame = [&](const TickFrame&) { peak = std::max(peak, heap_in_use()); };
  run_inproc(sub, o);
  return static_cast<double>(peak - before);
}
}  // namespace

std::uint64_t inproc_memory_estimate(const Scenario& s) {
  if (s.drones.size() <= 64) return 0;
  const double n = flying_count(s);
  const double h4 = heap_of_first_flying(s, 4), h8 = heap_of_first_flying(s, 8);
  const double a = std::max(0.0, (h8 - 2 * h4) / 32.0);  // h(m) = a m (m - 1) + b m: h8 - 2 h4 = 32 a
  const double b = std::max(0.0, (h4 - 12 * a) / 4.0);
  const double total = n * (n - 1) * a + static_cast<double>(s.drones.size()) * b;
  return static_cast<std::uint64_t>(std::min(total, 1.8e19));
}

}  // namespace swarmsim::sim
