#include "swarmsim/sim/inproc.hpp"

#include <chrono>

#include "swarmsim/core/so3.hpp"
#include "swarmsim/plant/dynamics.hpp"
#include "swarmsim/sim/inbox.hpp"
#include "swarmsim/sim/metrics.hpp"
#include "swarmsim/sim/setup.hpp"
#include "swarmsim/sim/trajectory_csv.hpp"

namespace swarmsim::sim {

namespace {

// Full information (Feedforward::full): true neighbour errors and their true rates.
void full_information(const Scenario& s, const agent::Formation& F, const TickFrame& frame,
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

RunOutput run_inproc(const Scenario& s, const InprocOptions& opt) {
  const auto wall0 = std::chrono::steady_clock::now();
  const std::size_t n = s.drones.size();
  const std::int64_t K = tick_count(s);
  const agent::Formation F = formation_of(s);

  std::vector<agent::Controller> controllers;
  std::vector<Inbox> inboxes;
  TickFrame frame = empty_frame(s);
  controllers.reserve(n);
  inboxes.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const DroneSpec& d = s.drones[i];
    controllers.emplace_back(controller_config(s, d));
    inboxes.emplace_back(s, i);
    frame.drones[i].x = frame.drones[i].is_virtual ? virtual_drone_state(s, d, 0.0) : d.initial;
  }
  // The links ran while the drones sat on the ground: preroll with every sender's t = 0 sample.
  for (std::size_t j = 0; j < n; ++j) {
    if (frame.drones[j].is_virtual) continue;
    const ErrorState e0 = resting_error_state(s, j);
    for (std::size_t i = 0; i < n; ++i)
      if (i != j && !frame.drones[i].is_virtual) inboxes[i].preroll(s.drones[j].id, e0);
  }

  MetricsAccumulator metrics(s);
  RunOutput out;
  if (opt.record_trajectories) {
    out.trajectories_csv.reserve(static_cast<std::size_t>(K) * n * 260);
    out.trajectories_csv = trajectory_csv_header();
  }
  const bool full = s.feedforward == Feedforward::full;
  std::vector<double> thrust(n, 0.0);
  std::vector<agent::NeighbourView> views;
  std::vector<agent::NeighbourRates> rates;

  for (std::int64_t k = 0; k < K; ++k) {
    if (opt.stop && opt.stop->load(std::memory_order_relaxed)) throw Interrupted();
    const double t = tick_time(s, k);
    frame.k = k;
    frame.t = t;
    // 1. Every agent publishes its error state (3.81); the links carry it.
    for (std::size_t j = 0; j < n; ++j) {
      DroneTick& dj = frame.drones[j];
      if (dj.is_virtual) {
        dj.x = virtual_drone_state(s, s.drones[j], t);
        continue;
      }
      dj.e = controllers[j].error_state(dj.x, t);
      for (std::size_t i = 0; i < n; ++i)
        if (i != j && !frame.drones[i].is_virtual) inboxes[i].deliver(dj.id, dj.e, k, t);
    }
    // 2. Every agent reads its neighbours and computes its command.
    if (full) {
      for (std::size_t i = 0; i < n; ++i) {
        if (frame.drones[i].is_virtual) continue;
        full_information(s, F, frame, thrust, i, views, rates);  // rates unused by the preview
        thrust[i] = controllers[i].thrust_preview(frame.drones[i].x, views, t);
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      DroneTick& di = frame.drones[i];
      if (di.is_virtual) continue;
      agent::ControlOutput c;
      if (full) {
        full_information(s, F, frame, thrust, i, views, rates);
        c = controllers[i].update(di.x, views, t, rates);
      } else {
        c = controllers[i].update(di.x, inboxes[i].read(t), t);
      }
      di.u = limited(s, c.command);
      di.status = c.status;
    }
    metrics.add(frame);
    if (opt.record_trajectories) append_trajectory_rows(frame, out.trajectories_csv);
    if (opt.on_frame) opt.on_frame(frame);
    // 3. The plant integrates [t, t + tick) with the commands held (RK4 substeps).
    for (std::size_t i = 0; i < n; ++i) {
      DroneTick& di = frame.drones[i];
      if (di.is_virtual) continue;
      di.x = plant_tick(s, i, di.x, di.u);
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  out.metrics = metrics.finish(wall);
  out.metrics["backend"] = "inproc";
  out.links = nlohmann::json::array();
  for (std::size_t i = 0; i < n; ++i)
    if (!frame.drones[i].is_virtual)
      for (auto& l : inboxes[i].stats_json()) out.links.push_back(l);
  return out;
}

}  // namespace swarmsim::sim
