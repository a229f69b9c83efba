#include "swarmsim/agent/position_law.hpp"

#include <cmath>
#include <algorithm>
#include <limits>

#include "swarmsim/core/so3.hpp"

namespace swarmsim::agent {

namespace {
constexpr std::size_t kBlock = 32;
// A block of neighbours for (3.132)'s weights: p_ij, p_ij' and p_ij,r in columns, and what
// block_weights makes of them.
struct NeighbourBlock {
  double px[kBlock], py[kBlock], pz[kBlock];  // p_ij [m]
  double qx[kBlock], qy[kBlock], qz[kBlock];  // p_ij' [m/s]
  double rx[kBlock], ry[kBlock], rz[kBlock];  // p_ij,r [m]
  double d[kBlock], dr[kBlock], c[kBlock], c_dot_dd[kBlock], d_dot[kBlock];
};

// d_ij, d_ij,r, the (3.132) weight c, dc/dd_ij and d_ij' (3.137) for a whole block, without a
// branch, so that the compiler vectorizes it (AVX2 where the CPU has it, SSE2 otherwise). Each
// expression is written as the one-neighbour loop writes it (Eigen's norm and dot of a Vec3 sum
// (x + y) + z): every operation is IEEE-rounded alike, so the bits are the same.
__attribute__((target_clones("avx2", "default"))) void block_weights(NeighbourBlock& b) {
  for (std::size_t k = 0; k < kBlock; ++k) {
    const double d = std::sqrt((b.px[k] * b.px[k] + b.py[k] * b.py[k]) + b.pz[k] * b.pz[k]);
    const double dr = std::sqrt((b.rx[k] * b.rx[k] + b.ry[k] * b.ry[k]) + b.rz[k] * b.rz[k]);
    const double d4 = d * d * d * d;
    b.d[k] = d;
    b.dr[k] = dr;
    b.c[k] = (dr - d) / (dr * d4);
    b.c_dot_dd[k] = (3.0 * d - 4.0 * dr) / (dr * d4 * d);
    b.d_dot[k] = ((b.px[k] * b.qx[k] + b.py[k] * b.qy[k]) + b.pz[k] * b.qz[k]) / d;
  }
}
}  // namespace

RepulsionWeight body_repulsion_weight(double d, double d_r, double contact) {
  const double s = d - contact;
  const double s_r = d_r - contact;
  const double s3 = s * s * s;
  const double w = (s_r - s) / (s_r * s3 * d);
  const double dw_dd = -1.0 / (s_r * s3 * d) - (s_r - s) * (3.0 * d + s) / (s_r * s3 * s * d * d);
  return {w, dw_dd};
}

PositionLawResult position_law(const OwnErrors& own, const Neighbours& neighbours,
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
  auto one_neighbour = [&](const NeighbourView& nb) {
    if (!nb.p_je_F.allFinite() || !nb.v_je_F.allFinite() || !nb.p_jr_F.allFinite()) {
      degrade(PositionStatus::neighbour_invalid);
      return;
    }
    const Vec3 p_ijr = own.p_r_F - nb.p_jr_F;
    const Vec3 p_ij = p_ijr - own.p_e + nb.p_je_F;  // (3.132), = rho_i - rho_j in F
    const double d_ij = p_ij.norm();
    const double d_ijr = p_ijr.norm();
    r.d_min = std::min(r.d_min, d_ij);
    if (g.k_avoid == 0.0) return;  // the term is absent: nothing is singular
    if (d_ijr < kCoincidentDistance) {
      degrade(PositionStatus::reference_coincident);
      return;
    }
    if (d_ij < kCoincidentDistance) {
      degrade(PositionStatus::neighbour_coincident);
      return;
    }
    double c, c_dot_dd;
    if (contact_m > 0.0) {  // personal space (§5.2): on s_ij = d_ij - 2 r
      if (d_ij - contact_m < kCoincidentDistance) {
        degrade(PositionStatus::neighbour_coincident);
        return;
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
  };
  // A block whose neighbours are all finite, apart and on constant references, under (3.132)'s own
  // weight: its weights at once (block_weights), then the sums in neighbour order, as one_neighbour
  // makes them. false (nothing summed): the block goes one neighbour at a time.
  auto whole_block = [&](std::span<const NeighbourView> block) {
    if (g.k_avoid == 0.0 || contact_m > 0.0) return false;
    NeighbourBlock b;
    bool ok = true;
    const std::size_t m = block.size();
    for (std::size_t k = 0; k < m; ++k) {
      const NeighbourView& nb = block[k];
      ok = ok & nb.p_je_F.allFinite() & nb.v_je_F.allFinite() & nb.p_jr_F.allFinite() &
           (own.p_r_dot_F - nb.p_jr_dot_F).isZero(0.0);
      const Vec3 p_ijr = own.p_r_F - nb.p_jr_F;
      const Vec3 p_ij = p_ijr - own.p_e + nb.p_je_F;
      const Vec3 p_ij_dot = -own.p_e_dot + (-Sf * nb.p_je_F + nb.v_je_F);
      b.px[k] = p_ij.x(), b.py[k] = p_ij.y(), b.pz[k] = p_ij.z();
      b.qx[k] = p_ij_dot.x(), b.qy[k] = p_ij_dot.y(), b.qz[k] = p_ij_dot.z();
      b.rx[k] = p_ijr.x(), b.ry[k] = p_ijr.y(), b.rz[k] = p_ijr.z();
    }
    if (!ok) return false;
    for (std::size_t k = m; k < kBlock; ++k)  // unused lanes
      b.px[k] = b.py[k] = b.pz[k] = b.qx[k] = b.qy[k] = b.qz[k] = b.rx[k] = b.ry[k] = b.rz[k] = 1.0;
    block_weights(b);
    for (std::size_t k = 0; k < m; ++k)  // false for a NaN or an infinite distance too
      ok = ok & (b.d[k] >= kCoincidentDistance) & (b.dr[k] >= kCoincidentDistance) &
           (b.d[k] <= std::numeric_limits<double>::max()) & (b.dr[k] <= std::numeric_limits<double>::max());
    if (!ok) return false;
    for (std::size_t k = 0; k < m; ++k) {
      r.d_min = std::min(r.d_min, b.d[k]);
      const Vec3 p_ij(b.px[k], b.py[k], b.pz[k]), p_ij_dot(b.qx[k], b.qy[k], b.qz[k]);
      repulsion += b.c[k] * p_ij;
      repulsion_dot += b.c_dot_dd[k] * b.d_dot[k] * p_ij + b.c[k] * p_ij_dot;
    }
    return true;
  };
  // Each run in blocks: a neighbour's terms do not depend on its block, and the sums go in order.
  for (const std::span<const NeighbourView> run : {neighbours.head, neighbours.tail})
    for (std::size_t j0 = 0; j0 < run.size(); j0 += kBlock) {
      const std::span<const NeighbourView> block = run.subspan(j0, std::min(kBlock, run.size() - j0));
      if (whole_block(block)) continue;
      for (const NeighbourView& nb : block) one_neighbour(nb);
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
