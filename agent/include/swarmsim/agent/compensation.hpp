#pragma once
// Delay compensation (docs/AGENT_MODEL.md, part "compensation"): a neighbour's error state as read,
// sent `age` seconds ago, carried forward to now along a model of its error dynamics (3.88). Pure.
#include "swarmsim/core/agent_model.hpp"
#include "swarmsim/core/gains.hpp"
#include "swarmsim/core/types.hpp"

namespace swarmsim::agent {

// (p_je, v_je) at t_send + age from their value at t_send, for
//   p_e' = -S(w_f) p_e + v_e,  v_e' = -S(w_f) v_e + u_e                        (3.88)
// with u_e = 0 (extrapolate) or u_e = -kp p_e - kv v_e (model; the sender's gains). The rotation part
// commutes with the rest, so the flow is exp(-S(w_f) age) times the 2x2 flow per axis, in closed form.
// age <= 0 or Compensation::none: e unchanged. The id is kept.
ErrorState compensate(const ErrorState& e, double age_s, Compensation mode, const PositionGains& sender,
                      const Vec3& omega_f_F);

}  // namespace swarmsim::agent
