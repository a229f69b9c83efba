#include "swarmsim/agent/point_law.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace swarmsim::agent {

namespace {
bool finite_gain(double g) { return std::isfinite(g); }
}  // namespace

PointMassLaw::PointMassLaw(const ControllerConfig& cfg, std::vector<PointReference> neighbours)
    : cfg_(cfg), R_f_(cfg.formation.R_f0), own_(point_reference(cfg.model, cfg.p_r_F, cfg.wave)),
      nbr_(std::move(neighbours)) {
  auto require = [&](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("point-mass law of drone " + std::to_string(cfg.id) + ": " + what);
  };
  const PointMassModel& m = cfg.model;
  require(is_point_mass(m.plant), "the model is not a point mass");
  require(m.dim >= 1 && m.dim <= 3, "dim must be 1, 2 or 3");
  require(m.plant == PlantModel::double_integrator || m.dim == 1, "a single-integrator law is 1D (3.6), (3.45)");
  require(m.plant == PlantModel::single_integrator || m.law == PointLaw::clf, "a double integrator runs (3.63) (law clf)");
  require(cfg.formation.omega_f_F.isZero(0.0), "F must not rotate (omega_f = 0)");
  require(cfg.gains.kp > 0 && finite_gain(cfg.gains.kp), "kp must be finite and > 0");
  require(cfg.gains.kv > 0 && finite_gain(cfg.gains.kv), "kv must be finite and > 0");
  require(cfg.gains.k_avoid >= 0 && finite_gain(cfg.gains.k_avoid), "k_avoid must be finite and >= 0");
  if (m.law == PointLaw::clf) {  // constant references: rho_ij,r and d_ij,r once; the references themselves not kept
    p_ijr_.reserve(nbr_.size());
    d_ijr_.reserve(nbr_.size());
    for (const PointReference& r : nbr_) {
      const Vec3 p_ijr = cfg.p_r_F - r.p_r_F;
      p_ijr_.push_back(p_ijr);
      d_ijr_.push_back(m.plant == PlantModel::single_integrator ? p_ijr.x() : p_ijr.head(m.dim).norm());  // signed in 1D
    }
    nbr_.clear();
    nbr_.shrink_to_fit();
  }
}

ErrorState PointMassLaw::error_state(const DroneState& x, double t) const {
  ErrorState e;
  e.id = cfg_.id;
  e.p_e_F = own_.at(t) - R_f_.transpose() * (x.rho_W - cfg_.formation.rho_f_W);  // (3.81a): -x~_i
  e.v_e_F = own_.rate(t) - R_f_.transpose() * x.v_W;                              // (3.81b): -v~_i
  return e;
}

ControlOutput PointMassLaw::update(const DroneState& x, std::span<const NeighbourView> nbrs, double t) const {
  ControlOutput out;
  out.f_d = Vec3::Zero();
  out.d_min = std::numeric_limits<double>::infinity();
  if (!x.rho_W.allFinite() || !x.v_W.allFinite() || !std::isfinite(t)) {
    out.status = Status::state_invalid;
    out.command = point_mass_command(Vec3::Zero());
    return out;
  }
  auto degrade = [&out](Status s) {
    if (static_cast<int>(s) > static_cast<int>(out.status)) out.status = s;
    ++out.neighbours_dropped;
  };
  const ErrorState e = error_state(x, t);
  const PositionGains& g = cfg_.gains;
  const int n = cfg_.model.dim;
  const std::size_t count = std::min(nbrs.size(), cfg_.model.law == PointLaw::apf ? nbr_.size() : d_ijr_.size());
  Vec3 u = Vec3::Zero();
  if (cfg_.model.plant == PlantModel::single_integrator) {  // 1D (validated)
    const double xt_i = -e.p_e_F.x();  // x~_i
    const bool apf = cfg_.model.law == PointLaw::apf;
    const double x_ir = apf ? own_.at(t).x() : 0.0;
    double sum = 0.0;
    for (std::size_t j = 0; j < count; ++j) {
      const NeighbourView& nb = nbrs[j];
      const double xt_j = -nb.p_je_F.x();
      if (!std::isfinite(xt_j)) {
        degrade(Status::neighbour_invalid);
        continue;
      }
      const double d_ijr = apf ? x_ir - nbr_[j].at(t).x() : d_ijr_[j];
      const double d_ij = xt_i - xt_j + d_ijr;  // (3.6), (3.46): d_ij = x~_i - x~_j + d_ij,r
      out.d_min = std::min(out.d_min, std::abs(d_ij));
      if (g.k_avoid == 0.0) continue;
      if (std::abs(d_ijr) < kCoincidentDistance) {
        degrade(Status::reference_coincident);
        continue;
      }
      if (std::abs(d_ij) < kCoincidentDistance) {
        degrade(Status::neighbour_coincident);
        continue;
      }
      const double apf_term = 1.0 / d_ij - 1.0 / d_ijr;          // (3.6)
      sum += apf ? apf_term : apf_term / (d_ij * d_ij);          // (3.45)
    }
    u.x() = apf ? own_.rate(t).x() - g.kp * xt_i + g.k_avoid * sum  // (3.6)
                : -g.kp * xt_i + g.k_avoid * sum;                   // (3.45)
  } else {
    // (3.63) for N agents: rho~_i = -p_ie, v~_i = -v_ie, rho_ij = rho_ij,r - p_ie + p_je (as (3.132)).
    Vec3 sum = Vec3::Zero();
    for (std::size_t j = 0; j < count; ++j) {
      const NeighbourView& nb = nbrs[j];
      if (!nb.p_je_F.allFinite()) {
        degrade(Status::neighbour_invalid);
        continue;
      }
      Vec3 rho_ij = (p_ijr_[j] - e.p_e_F) + nb.p_je_F;
      for (int a = n; a < 3; ++a) rho_ij[a] = 0.0;
      const double dd = rho_ij.squaredNorm();
      const double d_ij = std::sqrt(dd);
      out.d_min = std::min(out.d_min, d_ij);
      if (g.k_avoid == 0.0) continue;
      const double d_ijr = d_ijr_[j];
      if (d_ijr < kCoincidentDistance) {
        degrade(Status::reference_coincident);
        continue;
      }
      if (d_ij < kCoincidentDistance) {
        degrade(Status::neighbour_coincident);
        continue;
      }
      sum += ((d_ijr - d_ij) / (d_ijr * dd * dd)) * rho_ij;  // (3.63) weight
    }
    u = g.kp * e.p_e_F + g.kv * e.v_e_F + g.k_avoid * sum;  // (3.63): -k rho~ - k v~ + k5 sum
    for (int a = n; a < 3; ++a) u[a] = 0.0;
  }
  if (!u.allFinite()) {
    out.status = Status::state_invalid;
    u = Vec3::Zero();
  }
  out.u_e = u;
  out.command = point_mass_command(R_f_ * u);
  return out;
}

}  // namespace swarmsim::agent
