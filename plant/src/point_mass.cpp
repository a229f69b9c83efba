#include "swarmsim/plant/point_mass.hpp"

namespace swarmsim::plant {

DroneState point_mass_step(const DroneState& x, const Vec3& u_W, double h, PlantModel model) {
  DroneState y = x;
  y.w_B = Vec3::Zero();
  if (model == PlantModel::single_integrator) {
    y.rho_W = x.rho_W + h * u_W;  // (3.1)
    y.v_W = u_W;
  } else {
    y.rho_W = x.rho_W + h * (x.v_W + (0.5 * h) * u_W);  // (3.58a)
    y.v_W = x.v_W + h * u_W;                             // (3.58b)
  }
  return y;
}

}  // namespace swarmsim::plant
