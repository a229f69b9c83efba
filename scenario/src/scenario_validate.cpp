#include "scenario_validate.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "expect_yaml.hpp"
#include "swarmsim/scenario/load.hpp"

namespace swarmsim {

namespace detail {

std::string format_number(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

Vec3 reference_position_W(const FormationFrame& f, const Vec3& p_r_F) {
  return f.rho_f_W + f.q_f0.toRotationMatrix() * p_r_F;
}

namespace {

std::string vec_text(const Vec3& v) {
  return "[" + format_number(v.x()) + ", " + format_number(v.y()) + ", " + format_number(v.z()) + "]";
}

// Wraps the caller's reporter so that the checks below can rely on it not returning.
class Checker {
 public:
  explicit Checker(const ValidationFailure& fail) : fail_(fail) {}

  [[noreturn]] void fail(const std::string& key, const std::string& reason,
                         const std::string& other_key = "") const {
    fail_(key, reason, other_key);
    throw std::logic_error("scenario validation reporter returned for " + key);
  }
  void finite(const std::string& key, double v) const {
    if (!std::isfinite(v)) fail(key, "must be finite, got " + format_number(v));
  }
  void finite(const std::string& key, const Vec3& v) const {
    if (!v.allFinite()) fail(key, "must be finite, got " + vec_text(v));
  }
  void positive(const std::string& key, double v, const std::string& unit) const {
    finite(key, v);
    if (!(v > 0.0)) fail(key, "must be > 0" + unit + ", got " + format_number(v));
  }
  void non_negative(const std::string& key, double v, const std::string& unit) const {
    finite(key, v);
    if (!(v >= 0.0)) fail(key, "must be >= 0" + unit + ", got " + format_number(v));
  }
  void unit_quaternion(const std::string& key, const Quat& q) const {
    if (!q.coeffs().allFinite() || std::abs(q.norm() - 1.0) > 1e-9)
      fail(key, "attitude quaternion must be finite and of unit norm");
  }

 private:
  const ValidationFailure& fail_;
};

constexpr double kHalfPi = 1.57079632679489661923;
bool is_flying_drone(const DroneSpec& d) { return d.kind == DroneKind::flying; }

bool name_char_ok(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
         c == '_' || c == '-';
}

// The law's options and the plant's models (docs/MODELS.md).
void check_models(const Scenario& s, const Checker& c) {
  if (s.saturation.enabled) {
    c.positive("law.saturation.f_min", s.saturation.f_min_N, " N (f_d (3.112) needs a thrust > 0)");
    c.finite("law.saturation.f_max", s.saturation.f_max_N);
    if (!(s.saturation.f_max_N > s.saturation.f_min_N))
      c.fail("law.saturation.f_max", "must be > f_min (" + format_number(s.saturation.f_min_N) + " N), got " +
                                         format_number(s.saturation.f_max_N) + " N");
    c.finite("law.saturation.tilt_max", s.saturation.tilt_max_rad);
    if (!(s.saturation.tilt_max_rad > 0.0 && s.saturation.tilt_max_rad < kHalfPi))
      c.fail("law.saturation.tilt_max", "must be in (0, pi/2) rad (then f_3d >= cos(tilt_max) > 0 and (3.118) is defined), got " +
                                            format_number(s.saturation.tilt_max_rad));
  }
  if (s.takeoff.enabled) {
    c.non_negative("takeoff.hold", s.takeoff.hold_s, " s");
    if (s.formation.omega_f_F != Vec3::Zero())
      c.fail("takeoff", "needs a fixed formation frame (omega_f = 0): the take-off climbs to a constant altitude");
  }
  if (s.motors.enabled) c.positive("motors.time_constant", s.motors.time_constant_s, " s");
  if (s.gusts.enabled) {
    c.non_negative("gusts.force_sigma", s.gusts.force_sigma_N, " N");
    c.non_negative("gusts.torque_sigma", s.gusts.torque_sigma_Nm, " N m");
    c.positive("gusts.correlation_time", s.gusts.correlation_time_s, " s");
  }
}

void check_globals(const Scenario& s, const Checker& c) {
  if (s.name.empty()) c.fail("name", "must not be empty");
  if (s.name.size() > kMaxScenarioName)
    c.fail("name", "at most " + std::to_string(kMaxScenarioName) + " characters (it names the results directory), got " +
                       std::to_string(s.name.size()));
  for (char ch : s.name)
    if (!name_char_ok(ch))
      c.fail("name", "may contain only letters, digits, '.', '_' and '-', got '" + s.name + "'");
  c.positive("duration", s.duration_s, " s");
  c.positive("control_rate", s.control_rate_hz, " Hz");
  c.positive("plant_rate", s.plant_rate_hz, " Hz");
  const double ratio = s.plant_rate_hz / s.control_rate_hz;
  if (std::round(ratio) < 1.0 || std::abs(ratio - std::round(ratio)) > 1e-9 * ratio)
    c.fail("plant_rate", "must be an integer multiple of control_rate (" +
                             format_number(s.control_rate_hz) + " Hz), got " +
                             format_number(s.plant_rate_hz) + " Hz");
  // The run's counts (sim/setup.hpp): K = round(duration x control_rate) ticks, at least one and
  // exact as a double; plant_rate / control_rate RK4 substeps per tick, an int.
  const double ticks = std::round(s.duration_s * s.control_rate_hz);
  if (ticks < 1.0)
    c.fail("duration", "must be at least one control tick (1 / control_rate = " +
                           format_number(1.0 / s.control_rate_hz) + " s), got " + format_number(s.duration_s) + " s");
  if (ticks > kMaxTicks)
    c.fail("duration", "gives more than 2^53 control ticks (duration x control_rate = " +
                           format_number(s.duration_s * s.control_rate_hz) + ")");
  if (std::round(ratio) > kMaxSubsteps)
    c.fail("plant_rate", "gives more than 2^31 - 1 RK4 substeps per control tick (plant_rate / control_rate = " +
                             format_number(ratio) + ")");
  c.positive("collision_radius", s.collision_radius_m, " m");
  if (s.seed > std::uint64_t(std::numeric_limits<std::int64_t>::max()))
    c.fail("seed", "must be at most 2^63 - 1");
  if (!(s.faults.lease_s > 0 && s.faults.lease_s <= 60))
    c.fail("faults.lease", "must be in (0, 60] s, got " + format_number(s.faults.lease_s));
  if (s.control_rate_hz > 0 && s.faults.lease_s < 4.0 / s.control_rate_hz)  // an agent's deadline is half a lease
    c.fail("faults.lease", "must be at least 4 control periods (" + format_number(4.0 / s.control_rate_hz) +
                               " s at " + format_number(s.control_rate_hz) + " Hz): half a lease must span two ticks, got " +
                               format_number(s.faults.lease_s));
  c.non_negative("faults.command_hold", s.faults.command_hold_s, " s");
  if (s.limits.enabled) {
    c.non_negative("actuator_limits.f_min", s.limits.f_min_N, " N");
    c.finite("actuator_limits.f_max", s.limits.f_max_N);
    if (!(s.limits.f_max_N > s.limits.f_min_N))
      c.fail("actuator_limits.f_max", "must be > f_min (" + format_number(s.limits.f_min_N) +
                                          " N), got " + format_number(s.limits.f_max_N) + " N");
    c.positive("actuator_limits.tau_max", s.limits.tau_max_Nm, " N m");
  }
  check_models(s, c);
  c.finite("formation.rho_f", s.formation.rho_f_W);
  c.unit_quaternion("formation.attitude_rpy", s.formation.q_f0);
  c.finite("formation.omega_f", s.formation.omega_f_F);
  if (s.drones.empty()) c.fail("drones", "must list at least one drone");
}

void check_drone(const Scenario& s, std::size_t i, const Checker& c) {
  const DroneSpec& d = s.drones[i];
  const std::string k = "drones[" + std::to_string(i) + "]";
  if (d.id < 0 || d.id > kMaxDroneId)
    c.fail(k + ".id", "must be in [0, " + std::to_string(kMaxDroneId) + "], got " + std::to_string(d.id));
  c.finite(k + ".reference", d.p_r_F);
  const Vec3 ref_W = reference_position_W(s.formation, d.p_r_F);
  if (ref_W.z() > 0.0)
    c.fail(k + ".reference", "is below the ground: its W position rho_f + R_f0 p_r = " + vec_text(ref_W) +
                                 " has z > 0 (NED: altitude h is z = -h)");
  if (d.kind == DroneKind::flying) {
    c.finite(k + ".start.position", d.initial.rho_W);
    if (d.initial.rho_W.z() > 0.0)
      c.fail(k + ".start.position", "is below the ground: z = " + format_number(d.initial.rho_W.z()) +
                                        " > 0 (NED: altitude h is z = -h)");
    c.finite(k + ".start.velocity", d.initial.v_W);
    c.unit_quaternion(k + ".start.attitude_rpy", d.initial.q_WB);
    c.finite(k + ".start.angular_velocity", d.initial.w_B);
  }
  c.positive(k + ".gains.kp", d.gains.kp, "");
  c.positive(k + ".gains.kv", d.gains.kv, "");
  c.non_negative(k + ".gains.k_avoid", d.gains.k_avoid, "");
  c.positive(k + ".attitude.k_w", d.attitude.k_w, "");
  c.positive(k + ".attitude.k_R", d.attitude.k_R, "");
  const Vec3& ka = d.attitude.k_att;
  c.finite(k + ".attitude.k_att", ka);
  if (!(ka.minCoeff() > 0.0)) c.fail(k + ".attitude.k_att", "components must be > 0, got " + vec_text(ka));
  if (ka.x() == ka.y() || ka.y() == ka.z() || ka.x() == ka.z())
    c.fail(k + ".attitude.k_att", "components must be pairwise distinct (4.14), got " + vec_text(ka));
  c.positive(k + ".body.mass", d.body.mass_kg, " kg");
  if (s.saturation.enabled && d.kind == DroneKind::flying) {
    const double w = d.body.mass_kg * kGravity;
    if (!(s.saturation.f_min_N < w && w < s.saturation.f_max_N))
      c.fail("law.saturation.f_max", "the thrust range [" + format_number(s.saturation.f_min_N) + ", " +
                                         format_number(s.saturation.f_max_N) + "] N must contain the hover thrust m g = " +
                                         format_number(w) + " N of drones[" + std::to_string(i) + "]");
  }
  c.positive(k + ".body.max_thrust", d.body.max_thrust_N, "N");
  c.finite(k + ".body.inertia", d.body.inertia_diag_kgm2);
  if (!(d.body.inertia_diag_kgm2.minCoeff() > 0.0))
    c.fail(k + ".body.inertia", "components must be > 0 kg m^2, got " + vec_text(d.body.inertia_diag_kgm2));
}

// Position at t = 0 in W; a virtual drone sits at its reference.
Vec3 start_position(const Scenario& s, const DroneSpec& d) {
  return d.kind == DroneKind::virtual_drone ? reference_position_W(s.formation, d.p_r_F) : d.initial.rho_W;
}

std::string start_key(const Scenario& s, std::size_t i) {
  const std::string k = "drones[" + std::to_string(i) + "]";
  return s.drones[i].kind == DroneKind::virtual_drone ? k + ".reference" : k + ".start.position";
}

void check_pairs(const Scenario& s, const Checker& c) {
  const auto key = [](std::size_t i) { return "drones[" + std::to_string(i) + "]"; };  // built only to fail
  std::vector<Vec3> start(s.drones.size());
  for (std::size_t i = 0; i < s.drones.size(); ++i) start[i] = start_position(s, s.drones[i]);
  for (std::size_t j = 1; j < s.drones.size(); ++j) {
    const DroneSpec& b = s.drones[j];
    for (std::size_t i = 0; i < j; ++i) {
      const DroneSpec& a = s.drones[i];
      if (a.id == b.id) c.fail(key(j) + ".id", "duplicate id " + std::to_string(b.id), key(i) + ".id");
      const double d_ijr = (a.p_r_F - b.p_r_F).norm();
      if (d_ijr < kMinSeparation_m)
        c.fail(key(j) + ".reference",
               "coincides with the reference of id " + std::to_string(a.id) + ": d_ij,r = " +
                   format_number(d_ijr) + " m < 1e-9 m (the law (3.132) divides by d_ij,r)",
               key(i) + ".reference");
      const double d_ij0 = (start[i] - start[j]).norm();
      const bool repelled = (is_flying_drone(a) && a.gains.k_avoid > 0) || (is_flying_drone(b) && b.gains.k_avoid > 0);
      if (s.personal_space && repelled) {
        const double contact = 2.0 * s.collision_radius_m;
        if (!(d_ijr > contact))
          c.fail(key(j) + ".reference",
                 "is within 2 collision_radius (" + format_number(contact) + " m) of the reference of id " +
                     std::to_string(a.id) + ": d_ij,r = " + format_number(d_ijr) +
                     " m; law.repulsion: bodies needs d_ij,r - 2 r > 0",
                 key(i) + ".reference");
        if (!(d_ij0 > contact))
          c.fail(start_key(s, j),
                 "starts in contact with id " + std::to_string(a.id) + ": d_ij(0) = " + format_number(d_ij0) +
                     " m <= 2 collision_radius; law.repulsion: bodies is singular there",
                 start_key(s, i));
      }
      if (d_ij0 < kMinSeparation_m)
        c.fail(start_key(s, j),
               "coincides at t = 0 with id " + std::to_string(a.id) + ": d_ij(0) = " + format_number(d_ij0) +
                   " m < 1e-9 m (the law (3.132) divides by d_ij)",
               start_key(s, i));
    }
  }
}

// Every override joins two flying drones of the scenario (a virtual drone has no agent, so no
// link). Index i counts the overrides in (from, to) order, the order scenario_to_yaml writes.
void check_link_ids(const Scenario& s, const Checker& c) {
  std::size_t i = 0;
  for (const auto& [pair, cfg] : s.links.overrides) {
    const std::string k = "links.overrides[" + std::to_string(i++) + "]";
    for (const auto& [end, id] : {std::pair<const char*, DroneId>{"from", pair.first}, {"to", pair.second}}) {
      const auto d = std::find_if(s.drones.begin(), s.drones.end(), [id = id](const DroneSpec& x) { return x.id == id; });
      if (d == s.drones.end())
        c.fail(k + "." + end, "no drone with id " + std::to_string(id) + " (link " + std::to_string(pair.first) +
                                  " -> " + std::to_string(pair.second) + ")");
      if (d->kind == DroneKind::virtual_drone)
        c.fail(k + "." + end, "drone " + std::to_string(id) + " is virtual: it has no agent, so no link (link " +
                                  std::to_string(pair.first) + " -> " + std::to_string(pair.second) + ")",
               "drones[" + std::to_string(d - s.drones.begin()) + "].kind");
    }
  }
}

// `model:` (docs/POINT_MASS.md): what each point-mass law assumes, checked up front.
void check_model(const Scenario& s, const Checker& c) {
  const PointMassModel& m = s.model;
  const auto key = [](std::size_t i) { return "drones[" + std::to_string(i) + "]"; };
  if (!is_point_mass(m.plant)) {
    for (std::size_t i = 0; i < s.drones.size(); ++i)
      if (s.drones[i].wave.amplitude_F != Vec3::Zero() || s.drones[i].wave.phase_rad != 0.0)
        c.fail(key(i) + ".reference_wave", "only for a point mass with law apf (model:)");
    return;
  }
  const bool single = m.plant == PlantModel::single_integrator;
  const bool apf = m.law == PointLaw::apf;
  if (single && m.dim != 1)
    c.fail("model.dim", "the single-integrator laws (3.6), (3.45) are 1D (signed distances): must be 1, got " +
                            std::to_string(m.dim));
  if (!single && apf) c.fail("model.law", "a double integrator runs (3.63): law clf, got apf");
  c.finite("model.reference_velocity", m.reference_velocity_F);
  c.non_negative("model.reference_frequency", m.reference_frequency_hz, " Hz");
  if (!apf && (m.reference_velocity_F != Vec3::Zero() || m.reference_frequency_hz != 0.0))
    c.fail(m.reference_velocity_F != Vec3::Zero() ? "model.reference_velocity" : "model.reference_frequency",
           "law clf ((3.45), (3.63)) needs a constant reference: only law apf (3.6) takes a moving one");
  if (s.feedforward != Feedforward::agent)
    c.fail("feedforward", "is the quadcopter's attitude feedforward: a point mass has none (leave it out)");
  if (s.limits.enabled) c.fail("actuator_limits", "bound a quadcopter's thrust and torque: a point mass has none");
  if (s.formation.omega_f_F != Vec3::Zero())
    c.fail("formation.omega_f", "must be 0 for a point mass: the laws (3.6), (3.45), (3.63) are stated in a fixed frame");
  if (s.formation.centre.active())
    c.fail("formation.centre", "not for a point mass: law apf moves its references with model.reference_velocity and reference_wave");
  if (!(s.agents == AgentsSpec{}))
    c.fail("agents", "is the quadcopter agents' model (docs/AGENT_MODEL.md): not for a point mass");
  const Mat3 R_f0 = s.formation.q_f0.normalized().toRotationMatrix();
  const double k_avoid = s.drones.front().gains.k_avoid;
  for (std::size_t i = 0; i < s.drones.size(); ++i) {
    const DroneSpec& d = s.drones[i];
    if (d.kind != DroneKind::flying) c.fail(key(i) + ".kind", "a point-mass network has no virtual drones");
    if (d.path.active())
      c.fail(key(i) + ".path", "not for a point mass: law apf moves its reference with model.reference_velocity and reference_wave");
    if (d.gains.k_avoid != k_avoid)
      c.fail(key(i) + ".gains.k_avoid", "is one gain of every pair in (3.6), (3.45), (3.63): must equal " +
                                            format_number(k_avoid) + " (drones[0]), got " + format_number(d.gains.k_avoid),
             key(0) + ".gains.k_avoid");
    c.finite(key(i) + ".reference_wave.amplitude", d.wave.amplitude_F);
    c.finite(key(i) + ".reference_wave.phase", d.wave.phase_rad);
    if (!apf && (d.wave.amplitude_F != Vec3::Zero() || d.wave.phase_rad != 0.0))
      c.fail(key(i) + ".reference_wave", "law clf ((3.45), (3.63)) needs a constant reference: only law apf (3.6) takes a wave");
    if (d.initial.q_WB.coeffs() != Quat::Identity().coeffs() || d.initial.w_B != Vec3::Zero())
      c.fail(key(i) + ".start.attitude_rpy", "a point mass has no attitude: leave attitude and angular_velocity out");
    // A dim-D point mass lives in the first dim axes of F: nothing beyond them, start or reference.
    const Vec3 p0_F = R_f0.transpose() * (d.initial.rho_W - s.formation.rho_f_W);
    const Vec3 v0_F = R_f0.transpose() * d.initial.v_W;
    for (int a = m.dim; a < 3; ++a) {
      const std::string axis = std::string(1, "xyz"[a]);
      if (d.p_r_F[a] != 0.0 || d.wave.amplitude_F[a] != 0.0)
        c.fail(key(i) + (d.p_r_F[a] != 0.0 ? ".reference" : ".reference_wave.amplitude"),
               "a " + std::to_string(m.dim) + "D point mass moves along the first " + std::to_string(m.dim) +
                   " axes of F: its " + axis + " component must be 0");
      if (std::abs(p0_F[a]) > 1e-12 || std::abs(v0_F[a]) > 1e-12)
        c.fail(key(i) + (std::abs(p0_F[a]) > 1e-12 ? ".start.position" : ".start.velocity"),
               "a " + std::to_string(m.dim) + "D point mass starts in the first " + std::to_string(m.dim) +
                   " axes of F (rho_f + R_f0 [.., 0]): its F " + axis + " component is " +
                   format_number(std::abs(p0_F[a]) > 1e-12 ? p0_F[a] : v0_F[a]) + ", must be 0");
    }
  }
  // (3.6) needs d_ij,r(t) != 0 for all t (3.11): with waves, d_ij,r(t) = d_ij,r(0 wave) + C sin(w t + psi) in 1D.
  if (!apf) return;
  for (std::size_t j = 1; j < s.drones.size(); ++j)
    for (std::size_t i = 0; i < j; ++i) {
      const DroneSpec& a = s.drones[i];
      const DroneSpec& b = s.drones[j];
      const double d0 = a.p_r_F.x() - b.p_r_F.x();
      const double C = std::hypot(a.wave.amplitude_F.x() * std::cos(a.wave.phase_rad) - b.wave.amplitude_F.x() * std::cos(b.wave.phase_rad),
                                  a.wave.amplitude_F.x() * std::sin(a.wave.phase_rad) - b.wave.amplitude_F.x() * std::sin(b.wave.phase_rad));
      if (!(std::abs(d0) > C + kMinSeparation_m))
        c.fail(key(j) + ".reference_wave", "the references of ids " + std::to_string(a.id) + " and " + std::to_string(b.id) +
                                               " meet: |d_ij,r| = " + format_number(std::abs(d0)) + " m swings by " +
                                               format_number(C) + " m (3.6 needs d_ij,r(t) != 0)",
               key(i) + ".reference_wave");
    }
}

}  // namespace

void check_scenario(const Scenario& s, const ValidationFailure& fail) {
  const Checker c(fail);
  check_globals(s, c);
  for (std::size_t i = 0; i < s.drones.size(); ++i) check_drone(s, i, c);
  check_pairs(s, c);
  check_model(s, c);
  check_link_ids(s, c);
  check_agents(s, fail);
  check_expect(s, fail);
}

}  // namespace detail

void validate_scenario(const Scenario& s) {
  detail::check_scenario(s, [&s](const std::string& key, const std::string& reason, const std::string& other) {
    throw ScenarioError(s.source_file, 0, 0, key, other.empty() ? reason : reason + " (see " + other + ")");
  });
}

}  // namespace swarmsim
