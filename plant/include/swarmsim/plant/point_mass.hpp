#pragma once
// The point-mass plants of thesis chapter 3.1-3.3 (docs/POINT_MASS.md), in W: the single integrator
// x' = u (3.1) and the double integrator rho' = v, v' = u (3.58), in 1D to 3D (the law decides which
// axes u acts on). No gravity, no ground, no attitude (q stays as it is, w = 0).
#include "swarmsim/core/point_mass.hpp"
#include "swarmsim/core/types.hpp"

namespace swarmsim::plant {

// [t, t + h) with u held (zero-order hold), integrated exactly: single integrator rho += h u, and v := u
// (the velocity over the step); double integrator rho += h v + h^2/2 u, v += h u.
DroneState point_mass_step(const DroneState& x, const Vec3& u_W, double h, PlantModel model);

}  // namespace swarmsim::plant
