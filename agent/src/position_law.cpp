#include "swarmsim/agent/position_law.hpp"

#include <cmath>
#include <limits>

#include "swarmsim/core/so3.hpp"

namespace swarmsim::agent {

RepulsionWeight body_repulsion_weight(double d, double d_r, double contact) {
  const double s = d - contact;
  const double s_r = d_r - contact;
  const double s3 = s * s * s;
  const double w = (s_r - s) / (s_r * s3 * d);
  const double dw_dd = -1.0 / (s_r * s3 * d) - (s_r - s) * (3.0 * d + s) / (s_r * s3 * s * d * d);
  return {w, dw_dd};
}

PositionLawResult position_law(const OwnErrors& own, std::span<const NeighbourView> neighbours,
                               const PositionGains& g, const Vec3& omega_f_F, double contact_m) {
  PositionLawResult r;
  r.d_min = std::numeric_limits<double>::infinity();
  Vec3 repulsion = Vec3::Zero();
  Vec3 repulsion_dot = Vec3::Zero();
  const Mat3 Sf = skew(omega_f_F);
  auto degrade = [&r](PositionStatus s) {
    if (static_cast<int>(s) > static_cast<int>(r.status)) r.status = s;
    ++r.neighbours_dropped;
  };
  for (const NeighbourView& nb : neighbours) {
    if (!nb.p_je_F.allFinite() || !nb.v_je_F.allFinite() || !nb.p_jr_F.allFinite()) {
      degrade(PositionStatus::neighbour_invalid);
      continue;
    }
    const Vec3 p_ijr = own.p_r_F - nb.p_jr_F;
    const Vec3 p_ij = p_ijr - own.p_e + nb.p_je_F;  // (3.132), = rho_i - rho_j in F
    const double d_ij = p_ij.norm();
    const double d_ijr = p_ijr.norm();
    r.d_min = std::min(r.d_min, d_ij);
    if (g.k_avoid == 0.0) continue;  // the term is absent: nothing is singular
    if (d_ijr < kCoincidentDistance) {
      degrade(PositionStatus::reference_coincident);
      continue;
    }
    if (d_ij < kCoincidentDistance) {
      degrade(PositionStatus::neighbour_coincident);
      continue;
    }
    double c, c_dot_dd;
    if (contact_m > 0.0) {  // personal space (§5.2): on s_ij = d_ij - 2 r
      if (d_ij - contact_m < kCoincidentDistance) {
        degrade(PositionStatus::neighbour_coincident);
        continue;
      }
      const RepulsionWeight rw = body_repulsion_weight(d_ij, d_ijr, contact_m);
      c = rw.w;
      c_dot_dd = rw.dw_dd;
    } else {
      const double d4 = d_ij * d_ij * d_ij * d_ij;
      c = (d_ijr - d_ij) / (d_ijr * d4);                         // (3.132) weight
      c_dot_dd = (3.0 * d_ij - 4.0 * d_ijr) / (d_ijr * d4 * d_ij);  // dc/dd_ij
    }
    const Vec3 p_je_dot = -Sf * nb.p_je_F + nb.v_je_F;               // (3.88a) for j
    const Vec3 p_ij_dot = -own.p_e_dot + p_je_dot;
    const double d_ij_dot = p_ij.dot(p_ij_dot) / d_ij;               // (3.137)
    repulsion += c * p_ij;
    repulsion_dot += c_dot_dd * d_ij_dot * p_ij + c * p_ij_dot;
    const Vec3 p_ijr_dot = own.p_r_dot_F - nb.p_jr_dot_F;
    if (!p_ijr_dot.isZero(0.0)) {  // time-varying references: p_ij' and c' through d_ijr
      const double d_ijr_dot = p_ijr.dot(p_ijr_dot) / d_ijr;
      const double dc_dd_ijr = 1.0 / (d_ijr * d_ijr * d_ij * d_ij * d_ij);  // c = 1/d^4 - 1/(d_ijr d^3)
      const double d_ij_dot_r = p_ij.dot(p_ijr_dot) / d_ij;                // the part of d_ij' from p_ijr'
      repulsion_dot += (c_dot_dd * d_ij_dot_r + dc_dd_ijr * d_ijr_dot) * p_ij + c * p_ijr_dot;
    }
  }
  // the take-off's offset; none: p_e itself, so that a -0 stays what it was
  const Vec3 p_track = own.p_e_track_offset.isZero(0.0) ? own.p_e : Vec3(own.p_e + own.p_e_track_offset);
  r.u_e = -g.kp * p_track - g.kv * own.v_e - g.k_avoid * repulsion;  // (3.132)
  r.repulsion_dot = repulsion_dot;
  r.u_e_dot = position_law_rate(own, r, g);
  return r;
}

Vec3 position_law_rate(const OwnErrors& own, const PositionLawResult& r, const PositionGains& g) {
  return -g.kp * own.p_e_dot - g.kv * own.v_e_dot - g.k_avoid * r.repulsion_dot;
}

}  // namespace swarmsim::agent
