#pragma once
// The N-agent virtual input (3.132) and its time derivative, in F.
#include <span>
#include <vector>

#include "swarmsim/core/types.hpp"
#include "swarmsim/core/gains.hpp"

namespace swarmsim::agent {

// A neighbour j as agent i sees it: its reference (shared layout) and its error state as read.
struct NeighbourView {
  DroneId id = 0;
  Vec3 p_jr_F = Vec3::Zero();  // reference of j in F [m]
  Vec3 p_je_F = Vec3::Zero();  // (3.81a) as received [m]
  Vec3 v_je_F = Vec3::Zero();  // (3.81b) as received [m/s]
  Vec3 p_jr_dot_F = Vec3::Zero();  // rate of p_jr (a time-varying reference, core/path.hpp) [m/s]
};

// Agent i's neighbours in scenario order without i, as one or two contiguous runs: a receiver's own
// views (one run), or every drone's view in a shared array with i's own slot skipped (two).
struct Neighbours {
  std::span<const NeighbourView> head, tail;
  Neighbours() = default;  // none
  Neighbours(std::span<const NeighbourView> all) : head(all) {}  // NOLINT: a run converts implicitly
  Neighbours(std::span<NeighbourView> all) : head(all) {}  // NOLINT
  Neighbours(const std::vector<NeighbourView>& all) : head(all) {}  // NOLINT
  Neighbours(std::span<const NeighbourView> h, std::span<const NeighbourView> t) : head(h), tail(t) {}
  std::size_t size() const { return head.size() + tail.size(); }
  const NeighbourView& operator[](std::size_t k) const { return k < head.size() ? head[k] : tail[k - head.size()]; }
};

enum class PositionStatus { ok, neighbour_invalid, reference_coincident, neighbour_coincident };

struct PositionLawResult {
  Vec3 u_e = Vec3::Zero();      // (3.132) [m/s^2]
  Vec3 u_e_dot = Vec3::Zero();  // d/dt (3.132) [m/s^3]
  double d_min = 0.0;           // smallest d_ij over the neighbours used [m] (inf if none)
  PositionStatus status = PositionStatus::ok;
  int neighbours_dropped = 0;   // neighbours left out of the sum (non-finite, d_ij or d_ijr ~ 0)
  Vec3 repulsion_dot = Vec3::Zero();  // d/dt of the sum over j in (3.132) [1/m^2 s] (no own rate in it)
};

// Agent i's own errors and their rates, in F.
struct OwnErrors {
  Vec3 p_r_F;      // reference p_ir [m]
  Vec3 p_e;        // (3.81a)
  Vec3 v_e;        // (3.81b)
  Vec3 p_e_dot;    // (3.88a)
  Vec3 v_e_dot;    // (3.88b)
  Vec3 p_r_dot_F = Vec3::Zero();  // rate of p_ir (a time-varying reference) [m/s]
  // Added to p_e in the tracking term only (not in p_ij): the take-off's reference offset
  // R_f^T (rho_takeoff - rho_r), constant while it lasts (docs/MODELS.md).
  Vec3 p_e_track_offset = Vec3::Zero();
};

// Below these, d_ij and d_ijr are treated as zero: the term is undefined there (reported, not applied).
inline constexpr double kCoincidentDistance = 1e-6;  // [m]

// u_ie = -kp p_ie - kv v_ie - k_avoid sum_j (d_ijr - d_ij)/(d_ijr d_ij^4) p_ij,  p_ij = p_ijr - p_ie + p_je (3.132).
// The rate uses p_je' = -S(w_f) p_je + v_je (3.88a): only what agent i receives; with time-varying
// references also p_ijr' (both references are known to every agent) and so d_ijr'.
// contact_m = 2 r > 0: personal space (§5.2), the repulsion on s_ij = d_ij - 2 r instead of d_ij,
// (s_ijr - s_ij)/(s_ijr s_ij^3 d_ij) p_ij, the gradient of (3.134)'s (1/s_ij - 1/s_ijr)^2 / 2; singular
// at contact (s_ij = 0: that term left out, neighbour_coincident). contact_m = 0 is (3.132) exactly.
PositionLawResult position_law(const OwnErrors& own, const Neighbours& neighbours,
                               const PositionGains& gains, const Vec3& omega_f_F, double contact_m = 0.0);

// The personal-space weight w(d) = (s_r - s)/(s_r s^3 d) with s = d - contact, s_r = d_r - contact,
// and dw/dd. contact = 0 gives (3.132)'s (d_r - d)/(d_r d^4) and (3 d - 4 d_r)/(d_r d^5).
struct RepulsionWeight {
  double w;
  double dw_dd;
};
RepulsionWeight body_repulsion_weight(double d_ij, double d_ijr, double contact_m);

// u_e_dot of (3.132) for the own errors `own` with the neighbours' sum of `r` (which does not depend on
// own.v_e_dot): what position_law(own, ...) returns as u_e_dot, without its loop over the neighbours.
Vec3 position_law_rate(const OwnErrors& own, const PositionLawResult& r, const PositionGains& gains);

}  // namespace swarmsim::agent
