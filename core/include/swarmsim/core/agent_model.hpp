#pragma once
// What one agent believes and when it acts (docs/AGENT_MODEL.md): its start and gating (thesis
// 4.2.3), its reference clock's offset (4.3, 5.2), its state estimate (4.1, 4.3) and how it
// compensates the delay of what it hears. Pure data; every part is off by default, and an agent
// with all parts off runs exactly as before they existed. Units: s, m, m/s.
#include <map>
#include <string_view>

#include "swarmsim/core/types.hpp"

namespace swarmsim {

// How agent i turns a neighbour's reading (p_je, v_je), sent `age` ago, into what it uses now.
//  none:        as read (the thesis).
//  extrapolate: along the unforced error dynamics (3.88) with u_je = 0: exact for a neighbour whose
//               acceleration is its reference's (a constant-velocity neighbour for constant references).
//  model:       along the neighbour's tracking law u_je = -kp_j p_je - kv_j v_je (3.132 without its
//               repulsion, which needs what j hears): exact for a neighbour that is tracking alone.
enum class Compensation { none, extrapolate, model };

// Start and gating (4.2.3 "Enabled Subsystems"), and the agent's clock.
struct AgentStart {
  double init_s = 0.0;          // sim time its process is initiated; before: silent, motors off [s]
  bool gate = false;            // law and estimator enabled only once every flying neighbour's
                                // first real sample (sent at t >= 0) has been read; motors off before
  double clock_offset_s = 0.0;  // its clock reads t + offset: references and stamps on that clock [s]
  bool operator==(const AgentStart&) const = default;
};

// State estimate (4.1: the drones fly on an internal estimator; 4.3: "less reliable when movement
// in the horizontal and vertical plane simultaneously is required"). Position and velocity only;
// attitude and body rates are used as they are (the gyro-based attitude estimate is taken as good).
struct EstimateModel {
  bool enabled = false;
  Vec3 lag_s = Vec3::Zero();     // first-order lag time constant per W axis [s], 0 = none
  Vec3 bias_p_m = Vec3::Zero();  // constant position bias per W axis [m]
  Vec3 bias_v_mps = Vec3::Zero();// constant velocity bias per W axis [m/s]
  Vec3 noise_p_m = Vec3::Zero(); // white position noise per tick, std dev per W axis [m]
  Vec3 noise_v_mps = Vec3::Zero();  // white velocity noise per tick, std dev [m/s]
  // Optical flow scaled by the estimated height: horizontal velocity estimated as v_xy h_hat / h
  // (h the altitude, h_hat its lagged, biased estimate), and the horizontal position integrates that
  // error (flow odometry). Off below min_height_m (on the ground the flow has no height to scale by).
  bool flow_coupling = false;
  double min_height_m = 0.1;     // [m] assumed
  bool operator==(const EstimateModel&) const = default;
};

struct AgentModel {
  Compensation compensation = Compensation::none;
  AgentStart start;
  EstimateModel estimate;
  bool operator==(const AgentModel&) const = default;
};

// Scenario `agents:` section: a default and overrides per drone id (each override is complete).
struct AgentsSpec {
  AgentModel default_agent;
  std::map<DroneId, AgentModel> overrides;
  const AgentModel& for_drone(DroneId id) const {
    auto it = overrides.find(id);
    return it == overrides.end() ? default_agent : it->second;
  }
  bool operator==(const AgentsSpec&) const = default;
};

inline std::string_view to_string(Compensation c) {
  switch (c) {
    case Compensation::none: return "none";
    case Compensation::extrapolate: return "extrapolate";
    case Compensation::model: return "model";
  }
  return "none";
}

}  // namespace swarmsim
