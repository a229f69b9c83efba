// The 1000-agent double-integrator swarm (scenarios/thesis/ch3-double-swarm.yaml) sampled at a given
// control rate: V (3.65) summed over the agents and the pairs at every tick, its largest rise in one
// tick, the peak speed, and the metrics' sampled and within-tick closest approaches and collisions.
// (3.69) says the continuous loop never raises V; what the sampled loop does is what this prints.
// --order also runs the swarm with its drones listed in reverse (the same system, every neighbour sum
// in the other order) and prints when the two runs' positions first differ by 1e-9, 1e-6, 1e-3, 0.1 m.
//   point_swarm_energy RATE_HZ SIM_SECONDS [--order] [SCENARIO]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "swarmsim/scenario/load.hpp"
#include "swarmsim/sim/inproc.hpp"

using namespace swarmsim;

namespace {

// (3.65) for N agents: sum_i kp_i/2 |rho~_i|^2 + 1/2 |v_i|^2 + sum_{i<j} k5/2 (1/d_ij - 1/d_ij,r)^2; (3.63) is -grad of it.
double V365(const Scenario& s, const sim::TickFrame& f) {
  const std::size_t n = f.drones.size();
  std::vector<Vec3> rho(n);
  double V = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    rho[i] = f.drones[i].x.rho_W - s.formation.rho_f_W;
    V += 0.5 * s.drones[i].gains.kp * (rho[i] - s.drones[i].p_r_F).squaredNorm() + 0.5 * f.drones[i].x.v_W.squaredNorm();
  }
  const double k5 = s.drones.front().gains.k_avoid;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const double e = 1.0 / (rho[i] - rho[j]).norm() - 1.0 / (s.drones[i].p_r_F - s.drones[j].p_r_F).norm();
      V += 0.5 * k5 * e * e;
    }
  return V;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: point_swarm_energy RATE_HZ SIM_SECONDS [--order] [SCENARIO]\n");
    return 3;
  }
  int arg = 3;
  const bool order = argc > arg && std::string(argv[arg]) == "--order";
  arg += order;
  const std::string file = argc > arg ? argv[arg] : std::string(SWARMSIM_SOURCE_DIR) + "/scenarios/thesis/ch3-double-swarm.yaml";
  Scenario s = load_scenario_file(file);
  s.control_rate_hz = s.plant_rate_hz = std::atof(argv[1]);
  s.duration_s = std::atof(argv[2]);
  std::vector<std::map<DroneId, Vec3>> reversed_rho;  // per tick, by id
  if (order) {
    Scenario r = s;
    std::reverse(r.drones.begin(), r.drones.end());
    sim::InprocOptions o;
    o.on_frame = [&](const sim::TickFrame& f) {
      auto& m = reversed_rho.emplace_back();
      for (const auto& d : f.drones) m[d.id] = d.x.rho_W;
    };
    sim::run_inproc(r, o);
  }
  const double levels[4] = {1e-9, 1e-6, 1e-3, 0.1};
  double first[4] = {NAN, NAN, NAN, NAN};
  double V_prev = NAN, V0 = NAN, V_max = 0.0, rise = 0.0, t_rise = 0.0, speed = 0.0, t_speed = 0.0;
  std::size_t tick = 0;
  sim::InprocOptions o;
  o.on_frame = [&](const sim::TickFrame& f) {
    const double V = V365(s, f);
    if (std::isnan(V0)) V0 = V;
    if (V - V_prev > rise) rise = V - V_prev, t_rise = f.t;
    V_prev = V;
    V_max = std::max(V_max, V);
    double apart = 0.0;
    for (const auto& d : f.drones) {
      if (d.x.v_W.norm() > speed) speed = d.x.v_W.norm(), t_speed = f.t;
      if (tick < reversed_rho.size()) apart = std::max(apart, (d.x.rho_W - reversed_rho[tick].at(d.id)).norm());
    }
    for (int l = 0; l < 4; ++l)
      if (std::isnan(first[l]) && apart > levels[l]) first[l] = f.t;
    ++tick;
  };
  const sim::RunOutput out = sim::run_inproc(s, o);
  const auto& m = out.metrics;
  std::printf("%7.0f Hz  %5.2f s  V(0) %.6g  V max %.6g  largest rise in a tick %.3g at t = %.3f s  peak speed %.4g m/s at t = %.3f s\n"
              "           min distance at the ticks %.4g m, within the ticks %.4g m; %zu collision episodes; V(end) %.6g\n",
              s.control_rate_hz, s.duration_s, V0, V_max, rise, t_rise, speed, t_speed,
              m["min_distance"]["value"].get<double>(), m["min_distance_within_tick"]["value"].get<double>(),
              m["collisions"].size(), V_prev);
  const auto& u = m["under_resolved_at"];
  if (u.is_null())
    std::printf("           resolved: no pair moved more than the collision distance relative to another in a tick\n");
  else
    std::printf("           under-resolved: pair %d-%d moved %.4g m relative to each other in the tick from t = %.4f s\n",
                u["pair"][0].get<int>(), u["pair"][1].get<int>(), u["relative_motion_m"].get<double>(), u["t"].get<double>());
  if (order)
    std::printf("           reversed order: positions first differ by 1e-9 m at t = %.3f s, 1e-6 m at %.3f s, 1e-3 m at %.3f s, "
                "0.1 m at %.3f s (nan: never)\n",
                first[0], first[1], first[2], first[3]);
  return 0;
}
