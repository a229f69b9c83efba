// swarm-plant in real time: at wall time t0 + t_{k+1} it steps [t_k, t_{k+1}] with the newest command
// that answers tick k (one that has not come is a deadline miss: the plant step's hold-then-motors-off
// policy), then publishes the states of tick k+1.
#include <optional>

#include "plant_loops.hpp"
#include "swarmsim/bus/wall_clock.hpp"
#include "swarmsim/core/exit_codes.hpp"
#include "swarmsim/node/convert.hpp"
#include "swarmsim/node/edge.hpp"
#include "swarmsim/plant/plant_step.hpp"
#include "swarmsim/scenario/setup.hpp"

namespace swarmsim::plant {

int plant_realtime_loop(const Scenario& s, const bus::RunControlMsg& start, PlantEndpoints& io,
                        const std::atomic<bool>& stop) {
  const std::int64_t K = tick_count(s);
  const std::int64_t tick_ns = node::tick_ns(s);
  PlantStep plant(s);
  const std::map<DroneId, std::size_t> index = flying_index(s);
  std::vector<std::int64_t> newest_tick(s.drones.size(), -1);
  std::vector<Command> newest(s.drones.size());
  std::vector<std::optional<Command>> answers(s.drones.size());
  std::vector<std::int64_t> last_heard(s.drones.size(), start.t0_wall_ns);
  std::vector<bool> lost(s.drones.size(), false);
  bool ever_lost = false;
  node::Edge edge(s);
  const auto lease_ns = static_cast<std::int64_t>(s.faults.lease_s * 1e9);
  bus::NodeReportMsg report;
  std::vector<bus::CommandMsg> got;
  bus::SwarmStateMsg frame;
  for (std::int64_t k = 0; k < K; ++k) {
    if (!node::sleep_until_wall(start.t0_wall_ns + k * tick_ns, stop)) return kExitInterrupted;
    if (bus::wall_clock_ns() - (start.t0_wall_ns + k * tick_ns) > tick_ns) ++report.late_wakeups;
    const double t = tick_time(s, k);
    if (k > 0) {  // step [t_{k-1}, t_k] with the commands that answered tick k - 1 by now
      got.clear();
      io.cmd_r.take(got);
      const std::int64_t now = bus::wall_clock_ns();
      for (const auto& m : got) {
        if (!edge.pass(m, 0, k - 1)) continue;  // garbage, or a tick not yet integrated
        auto it = index.find(m.id);
        if (it == index.end() || m.tick <= newest_tick[it->second]) continue;
        newest_tick[it->second] = m.tick;
        newest[it->second] = node::to_command(m);
        last_heard[it->second] = now;
        if (lost[it->second]) {
          lost[it->second] = false;
          io.status.publish_event(bus::ProcessState::running,
                                  node::peer_event(bus::EventKind::agent_back, m.id, k, t, bus::Detection::none, {}),
                                  "agent " + std::to_string(m.id) + " back at tick " + std::to_string(k));
        }
      }
      // The DDS deadline (faults.lease_s) names an agent that stopped commanding: an agent_lost event. A miss
      // counts only after half a lease of silence (one reported just before its commands came back does not);
      // the backstop on this plant's clock is two leases without a command, as in lockstep (docs/FAULTS.md).
      const auto lose = [&](std::size_t i, bus::Detection by) {
        lost[i] = ever_lost = true;
        io.status.publish_event(bus::ProcessState::running,
                                node::peer_event(bus::EventKind::agent_lost, s.drones[i].id, k, t, by,
                                                 std::chrono::nanoseconds(now - last_heard[i]), io.cmd_r.writers_not_alive()),
                                lost_message(s, s.drones[i].id, k, by));
      };
      for (std::int64_t key : io.cmd_r.take_silenced()) {
        auto it = index.find(static_cast<DroneId>(key));
        if (it != index.end() && !lost[it->second] && now - last_heard[it->second] >= lease_ns / 2)
          lose(it->second, bus::Detection::deadline);
      }
      for (std::size_t i : plant.flying())
        if (!lost[i] && now - last_heard[i] >= 2 * lease_ns) lose(i, bus::Detection::timeout);
      for (std::size_t i : plant.flying()) {
        answers[i].reset();
        if (newest_tick[i] == k - 1) answers[i] = newest[i];
        else ++report.command_misses;
      }
      plant.step(tick_time(s, k - 1), answers);
    }
    frame.tick = k;
    frame.t = t;
    frame.drones.clear();
    for (std::size_t i : plant.flying()) frame.drones.push_back(node::to_msg(s.drones[i].id, plant.state(i), plant.on_ground(i)));
    io.state_w.write(frame);
  }
  report.rejected = edge.counts();
  report.ticks = K;
  io.status.finish(bus::ProcessState::done, K, report,
                   std::to_string(report.command_misses) + " command misses, " + std::to_string(report.late_wakeups) +
                       " late wake-ups");
  io.status.flush();
  io.state_w.wait_acknowledged(std::chrono::seconds(2));
  return ever_lost ? kExitPeerLost : kExitOk;
}

}  // namespace swarmsim::plant
