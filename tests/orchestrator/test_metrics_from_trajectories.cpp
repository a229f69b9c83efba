// metrics.json's per-drone figures recomputed from trajectories.csv (docs/RESULTS.md), for short
// inproc runs of `swarm run`: max_tilt_deg, thrust_range_N, controller_status_ticks, rms,
// rms_modified, final_p_e, final_v_e, final_position_error, first_reach_time and the tick count; and the
// run's pair figures: the smallest distance at the ticks (overall, with its pair and time) and the
// collision episodes (a pair's consecutive ticks closer than collision_distance_m).
// Every expected value comes from the CSV and the definitions in docs/RESULTS.md, not from the
// metrics code. The CSV is in shortest round-trip form, so a value copied from a tick (final_*,
// the thrust extremes) must be equal bit for bit; sums are compared to 1e-12 relative.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <map>
#include <set>

#include "../dds/dds_test_support.hpp"

using namespace swarmsim::dds::test;

namespace {

struct Row {
  double t;
  int id;
  double x, y, z;  // rho_W [m]
  double qw, qx, qy, qz, f;
  double p_e[3], v_e[3];
  std::string status;
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) out.push_back(cell);
  return out;
}

// The rows of trajectories.csv, located by the header names of docs/RESULTS.md.
std::vector<Row> read_csv(const fs::path& p) {
  std::istringstream in(read_file(p));
  std::string line;
  REQUIRE(std::getline(in, line));
  const std::vector<std::string> head = split(line);
  std::map<std::string, std::size_t> col;
  for (std::size_t i = 0; i < head.size(); ++i) col[head[i]] = i;
  for (const char* c : {"t", "id", "x", "y", "z", "qw", "qx", "qy", "qz", "f", "p_e_x", "p_e_y", "p_e_z", "v_e_x", "v_e_y", "v_e_z",
                        "status"})
    REQUIRE(col.count(c) == 1);
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    const auto c = split(line);
    REQUIRE(c.size() == head.size());
    auto d = [&](const char* name) { return std::stod(c[col.at(name)]); };
    Row r;
    r.t = d("t");
    r.id = std::stoi(c[col.at("id")]);
    r.x = d("x"), r.y = d("y"), r.z = d("z");
    r.qw = d("qw"), r.qx = d("qx"), r.qy = d("qy"), r.qz = d("qz"), r.f = d("f");
    const char* pe[3] = {"p_e_x", "p_e_y", "p_e_z"};
    const char* ve[3] = {"v_e_x", "v_e_y", "v_e_z"};
    for (int k = 0; k < 3; ++k) r.p_e[k] = d(pe[k]), r.v_e[k] = d(ve[k]);
    r.status = c[col.at("status")];
    rows.push_back(r);
  }
  return rows;
}

// Angle between body z and W z: the W z component of R e3 is R(2,2) = (qw^2 - qx^2 - qy^2 + qz^2) / |q|^2.
double tilt_deg(const Row& r) {
  const double n2 = r.qw * r.qw + r.qx * r.qx + r.qy * r.qy + r.qz * r.qz;
  const double c = (r.qw * r.qw - r.qx * r.qx - r.qy * r.qy + r.qz * r.qz) / n2;
  return std::acos(std::max(-1.0, std::min(1.0, c))) * 180.0 / M_PI;
}

int sign(double v) { return (v > 0) - (v < 0); }

void check_run(const std::string& tag, const fs::path& scenario) {
  TempDir dir("metrics-" + tag);
  SwarmRun r;
  REQUIRE(run_swarm(dir, tag, scenario, {"--quiet"}, &r) == 0);
  const auto m = nlohmann::json::parse(read_file(r.out_dir / "metrics.json"));
  const std::vector<Row> rows = read_csv(r.out_dir / "trajectories.csv");
  const double Dt = m.at("duration_s").get<double>();
  const long ticks = m.at("ticks").get<long>();

  std::map<int, std::vector<const Row*>> by_id;
  for (const Row& row : rows) by_id[row.id].push_back(&row);
  // Virtual drones are in the CSV (status `virtual`) but not in drones[] ("per flying drone").
  std::set<int> flying;
  for (const auto& [id, v] : by_id) {
    INFO("drone " << id);
    CHECK(static_cast<long>(v.size()) == ticks);  // one row per drone per control tick
    if (v.front()->status != "virtual") flying.insert(id);
  }
  REQUIRE(m.at("drones").size() == flying.size());

  // Pair figures from the positions, every drone (virtual ones too: a real drone can hit one).
  const double contact = m.at("collision_distance_m").get<double>();
  std::vector<int> ids;
  for (const auto& [id, v] : by_id) ids.push_back(id);
  double d_min = INFINITY, t_min = 0;
  std::pair<int, int> pair_min{0, 0};
  long episodes = 0;
  for (std::size_t a = 0; a < ids.size(); ++a)
    for (std::size_t b = a + 1; b < ids.size(); ++b) {
      const auto& va = by_id.at(ids[a]);
      const auto& vb = by_id.at(ids[b]);
      bool in_contact = false;
      for (std::size_t k = 0; k < va.size(); ++k) {
        const double dx = va[k]->x - vb[k]->x, dy = va[k]->y - vb[k]->y, dz = va[k]->z - vb[k]->z;
        const double dist = std::sqrt(dx * dx + dy * dy + dz * dz);
        if (dist < d_min) d_min = dist, t_min = va[k]->t, pair_min = {ids[a], ids[b]};
        if (dist < contact && !in_contact) ++episodes;
        in_contact = dist < contact;
      }
    }
  INFO(tag << ": pair figures");
  CHECK(m.at("min_distance").at("value").get<double>() == Approx(d_min).epsilon(1e-14));
  CHECK(m.at("min_distance").at("t").get<double>() == t_min);
  const auto mp = m.at("min_distance").at("pair");
  CHECK(std::minmax(mp[0].get<int>(), mp[1].get<int>()) == std::minmax(pair_min.first, pair_min.second));
  CHECK(static_cast<long>(m.at("collisions").size()) == episodes);

  for (const auto& d : m.at("drones")) {
    const int id = d.at("id").get<int>();
    INFO(tag << ": drone " << id);
    REQUIRE(flying.count(id) == 1);
    const auto& v = by_id.at(id);
    const std::size_t n = v.size();
    // Ticks in time order: t_k = k / control_rate.
    for (std::size_t k = 1; k < n; ++k) REQUIRE(v[k]->t > v[k - 1]->t);

    double tilt = 0, fmin = INFINITY, fmax = -INFINITY;
    double sum_sq[3] = {0, 0, 0};
    std::map<std::string, long> status;
    for (const Row* row : v) {
      tilt = std::max(tilt, tilt_deg(*row));
      fmin = std::min(fmin, row->f);
      fmax = std::max(fmax, row->f);
      for (int k = 0; k < 3; ++k) sum_sq[k] += row->p_e[k] * row->p_e[k];
      ++status[row->status];
    }
    // max_tilt_deg: near 180 deg acos amplifies the last bit of R(2,2) to ~1e-6 deg.
    CHECK(d.at("max_tilt_deg").get<double>() == Approx(tilt).margin(1e-5));
    CHECK(d.at("thrust_range_N")[0].get<double>() == fmin);
    CHECK(d.at("thrust_range_N")[1].get<double>() == fmax);
    std::map<std::string, long> got;
    for (auto it = d.at("controller_status_ticks").begin(); it != d.at("controller_status_ticks").end(); ++it)
      got[it.key()] = it.value().get<long>();
    CHECK(got == status);

    const char* axes[3] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k) {
      INFO("axis " << axes[k]);
      // rms: the ordinary RMS sqrt(mean p_e,k^2); rms_modified (4.15): (1/Dt) sqrt(sum p_e,k^2).
      CHECK(d.at("rms").at(axes[k]).get<double>() == Approx(std::sqrt(sum_sq[k] / n)).epsilon(1e-12));
      CHECK(d.at("rms_modified").at(axes[k]).get<double>() == Approx(std::sqrt(sum_sq[k]) / Dt).epsilon(1e-12));
      // final_*: the last tick, bit for bit.
      CHECK(d.at("final_p_e")[k].get<double>() == v.back()->p_e[k]);
      CHECK(d.at("final_v_e")[k].get<double>() == v.back()->v_e[k]);
      // first_reach_time: first tick at which p_e,k changes sign or is 0; 0 if it starts at 0; null if never.
      const int s0 = sign(v.front()->p_e[k]);
      double first = -1;
      for (const Row* row : v)
        if (s0 == 0 || sign(row->p_e[k]) != s0) {
          first = row->t;
          break;
        }
      if (first < 0)
        CHECK(d.at("first_reach_time").at(axes[k]).is_null());
      else
        CHECK(d.at("first_reach_time").at(axes[k]).get<double>() == first);
    }
    const double* pe = v.back()->p_e;
    CHECK(d.at("final_position_error").get<double>() ==
          Approx(std::sqrt(pe[0] * pe[0] + pe[1] * pe[1] + pe[2] * pe[2])).epsilon(1e-14));
  }
}

}  // namespace

TEST_CASE("metrics.json per-drone figures follow from trajectories.csv: two drones crossing", "[metrics]") {
  TempDir dir("metrics-scn");
  check_run("crossing", scenario_copy(dir, "crossing-k5-0.5", 3.0));
}

TEST_CASE("metrics.json per-drone figures follow from trajectories.csv: hexagon with lossy stale-zero links",
          "[metrics]") {
  // 6 drones, delay 0.15 s, loss 5 %, stale zero: thrust up to hundreds of N and flips (tilt near 180 deg).
  check_run("hexagon", fs::path(SWARMSIM_SOURCE_DIR) / "scenarios/stress/hexagon-swap-stale-zero.yaml");
}

TEST_CASE("metrics.json per-drone figures follow from trajectories.csv: virtual drones are left out", "[metrics]") {
  TempDir dir("metrics-scn");
  check_run("virtual", scenario_copy(dir, "virtual-k5-1", 4.0));
}

TEST_CASE("metrics.json pair figures follow from trajectories.csv: the k5 = 0 crossing collides", "[metrics]") {
  // Without repulsion the two drones pass 1.6 cm apart (thesis 4.3): one collision episode.
  TempDir dir("metrics-scn");
  check_run("collide", scenario_copy(dir, "crossing-k5-0", 6.0));
}
