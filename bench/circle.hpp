#pragma once
// The benches' N-drone swarm: N drones on a circle of radius 0.25 N / pi + 0.5 (neighbours about
// 0.5 m apart), each swapping to the antipodal point, k_avoid 0.3, ideal links: the settings of
// scenarios/thesis/swap8-kavoid.yaml (bench/circle_scenario.py writes the same swarm as a file).
#include <cmath>
#include <string>

#include "swarmsim/scenario/load.hpp"

namespace swarmsim::bench {

inline Scenario thesis(const char* name) {
  return load_scenario_file(std::string(SWARMSIM_SOURCE_DIR) + "/scenarios/thesis/" + name + ".yaml");
}

inline Scenario circle_swap(int n, double duration) {
  Scenario s = thesis("swap8-kavoid");
  s.name = "circle" + std::to_string(n);
  s.duration_s = duration;
  const DroneSpec proto = s.drones.front();
  s.drones.clear();
  const double r = 0.25 * n / 3.14159265358979323846 + 0.5;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * 3.14159265358979323846 * i / n;
    DroneSpec d = proto;
    d.id = i + 1;
    d.initial = DroneState{};
    d.initial.rho_W = Vec3(r * std::cos(a), r * std::sin(a), 0.0);
    d.p_r_F = Vec3(-r * std::cos(a), -r * std::sin(a), 0.0);
    s.drones.push_back(d);
  }
  return s;
}

}  // namespace swarmsim::bench
