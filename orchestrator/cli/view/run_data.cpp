#include "run_data.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "swarmsim/scenario/load.hpp"
#include "swarmsim/scenario/setup.hpp"

namespace swarmsim::cli {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw RunDataError(p.string() + ": cannot be read");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

json read_json(const fs::path& p) {
  try {
    return json::parse(slurp(p));
  } catch (const json::parse_error& e) {
    throw RunDataError(p.string() + ": not valid JSON: " + e.what());
  }
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t a = 0;
  for (std::size_t b; (b = line.find(',', a)) != std::string_view::npos; a = b + 1) out.push_back(line.substr(a, b - a));
  out.push_back(line.substr(a));
  return out;
}

double number(std::string_view v, const fs::path& file, std::size_t line) {
  double x = 0.0;
  const auto r = std::from_chars(v.data(), v.data() + v.size(), x);
  if (r.ec != std::errc() || r.ptr != v.data() + v.size())
    throw RunDataError(file.string() + ":" + std::to_string(line) + ": '" + std::string(v) + "' is not a number");
  return x;
}

// Rounded for the page: 0.1 mm, 5 significant digits below 1 (a JSON number, never NaN: null).
json rounded(double v) {
  if (!std::isfinite(v)) return nullptr;
  const double scale = std::abs(v) < 1.0 ? 1e5 : 1e4;
  return std::round(v * scale) / scale;
}

std::int8_t read_code(std::string_view r) {
  static const char* kReads[] = {"fresh", "held", "predicted", "zeroed", "none"};
  for (std::int8_t i = 0; i < 5; ++i)
    if (r == kReads[i]) return i;
  return -1;
}

}  // namespace

json read_run_data(const fs::path& dir, std::int64_t stride, bool for_export) {
  if (!fs::is_directory(dir)) throw RunDataError(dir.string() + ": not a results directory (no such directory)");
  const json metrics = read_json(dir / "metrics.json");
  Scenario s;
  try {
    s = load_scenario_file((dir / "scenario.yaml").string());
  } catch (const ScenarioError& e) {
    throw RunDataError(e.what());
  }
  const fs::path traj = dir / "trajectories.csv";
  if (!fs::exists(traj)) throw RunDataError(traj.string() + ": no such file (swarm view and swarm export read trajectories.csv: "
                                         "not a run made with --no-trajectories or an HDF5 trajectories format)");

  // trajectories.csv: rows tick by tick, every drone in scenario order; only the columns drawn.
  std::ifstream in(traj);
  std::string line;
  if (!std::getline(in, line)) throw RunDataError(traj.string() + ": empty");
  const std::string header_line = line;
  const std::vector<std::string_view> header = split(header_line);
  std::map<std::string, std::size_t> col;
  for (std::size_t c = 0; c < header.size(); ++c) col[std::string(header[c])] = c;
  for (const char* need : {"t", "id", "x", "y", "z"})
    if (!col.count(need)) throw RunDataError(traj.string() + ": column '" + need + "' missing");
  const bool has_pe = col.count("p_e_x") && col.count("p_e_y") && col.count("p_e_z");
  const bool has_q = for_export && col.count("qw") && col.count("qx") && col.count("qy") && col.count("qz");
  const std::size_t n = s.drones.size();
  const std::int64_t ticks = metrics.value("ticks", std::int64_t{0});
  if (stride <= 0) {  // from the rows the file has (with --trajectories-every K, a row per K ticks)
    std::ifstream count(traj, std::ios::binary);
    std::int64_t lines = 0;
    for (char buf[1 << 16]; count.read(buf, sizeof buf) || count.gcount() > 0;)
      lines += std::count(buf, buf + count.gcount(), '\n');
    const std::int64_t frames = (lines - 1) / static_cast<std::int64_t>(std::max<std::size_t>(n, 1));
    stride = std::max<std::int64_t>(1, (frames + kViewFrames - 1) / kViewFrames);
  }

  struct Series {
    std::vector<double> x, y, z, pe, pex, pey, pez, qw, qx, qy, qz;
  };
  std::vector<Series> series(n);
  std::vector<double> t;
  std::size_t lineno = 1;
  std::int64_t row = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty()) continue;
    const std::int64_t tick = row / static_cast<std::int64_t>(n);
    const std::size_t j = static_cast<std::size_t>(row % static_cast<std::int64_t>(n));
    ++row;
    if (tick % stride) continue;
    const std::vector<std::string_view> f = split(line);
    if (f.size() != header.size())
      throw RunDataError(traj.string() + ":" + std::to_string(lineno) + ": " + std::to_string(f.size()) +
                         " fields, the header has " + std::to_string(header.size()));
    if (number(f[col["id"]], traj, lineno) != static_cast<double>(s.drones[j].id))
      throw RunDataError(traj.string() + ":" + std::to_string(lineno) + ": drone " + std::string(f[col["id"]]) +
                         " where scenario.yaml has drone " + std::to_string(s.drones[j].id) + " (rows in scenario order)");
    if (j == 0) t.push_back(number(f[col["t"]], traj, lineno));
    Series& d = series[j];
    auto num = [&](const char* c) { return number(f[col[c]], traj, lineno); };
    d.x.push_back(num("x"));
    d.y.push_back(num("y"));
    d.z.push_back(num("z"));
    if (has_pe) {
      const double ex = num("p_e_x"), ey = num("p_e_y"), ez = num("p_e_z");
      d.pe.push_back(std::sqrt(ex * ex + ey * ey + ez * ez));
      if (for_export) {
        d.pex.push_back(ex);
        d.pey.push_back(ey);
        d.pez.push_back(ez);
      }
    }
    if (has_q) {
      d.qw.push_back(num("qw"));
      d.qx.push_back(num("qx"));
      d.qy.push_back(num("qy"));
      d.qz.push_back(num("qz"));
    }
  }
  if (row == 0) throw RunDataError(traj.string() + ": no data rows");
  if (row % static_cast<std::int64_t>(n))
    throw RunDataError(traj.string() + ": " + std::to_string(row) + " rows are not whole ticks of " + std::to_string(n) + " drones");

  json drones = json::array();
  for (std::size_t j = 0; j < n; ++j) {
    auto arr = [&](const std::vector<double>& v) {
      json a = json::array();
      for (double x : v) a.push_back(rounded(x));
      return a;
    };
    json d = {{"id", s.drones[j].id}, {"kind", is_flying(s.drones[j]) ? "flying" : "virtual"},
              {"x", arr(series[j].x)}, {"y", arr(series[j].y)}, {"z", arr(series[j].z)},
              {"pe", has_pe ? arr(series[j].pe) : json(nullptr)}};
    if (has_q) {
      json q = json::array();  // full precision: attitudes are for export
      for (std::size_t k = 0; k < series[j].qw.size(); ++k) q.push_back({series[j].qw[k], series[j].qx[k], series[j].qy[k], series[j].qz[k]});
      d["q"] = q;
    }
    if (has_pe && for_export) {
      json e = json::array();  // full precision, for export
      for (std::size_t k = 0; k < series[j].pex.size(); ++k) e.push_back({series[j].pex[k], series[j].pey[k], series[j].pez[k]});
      d["pe_xyz"] = e;
    }
    drones.push_back(d);
  }
  json times = json::array();
  for (double x : t) times.push_back(x);

  // link_record.csv (optional): [from, to, k, ticks, read code, age_s] rows.
  json record = nullptr;
  if (const fs::path lr = dir / "link_record.csv"; fs::exists(lr)) {
    std::ifstream rin(lr);
    std::string head;
    std::getline(rin, head);
    const std::vector<std::string_view> h = split(head);
    std::map<std::string, std::size_t> c;
    for (std::size_t i = 0; i < h.size(); ++i) c[std::string(h[i])] = i;
    for (const char* need : {"from", "to", "k", "ticks", "read", "age_s"})
      if (!c.count(need)) throw RunDataError(lr.string() + ": column '" + need + "' missing");
    record = json::array();
    std::size_t ln = 1;
    while (std::getline(rin, line)) {
      ++ln;
      if (line.empty()) continue;
      const std::vector<std::string_view> f = split(line);
      if (f.size() != h.size()) throw RunDataError(lr.string() + ":" + std::to_string(ln) + ": wrong number of fields");
      const std::int8_t code = read_code(f[c["read"]]);
      if (code < 0) throw RunDataError(lr.string() + ":" + std::to_string(ln) + ": unknown read '" + std::string(f[c["read"]]) + "'");
      record.push_back({static_cast<std::int64_t>(number(f[c["from"]], lr, ln)), static_cast<std::int64_t>(number(f[c["to"]], lr, ln)),
                        static_cast<std::int64_t>(number(f[c["k"]], lr, ln)), static_cast<std::int64_t>(number(f[c["ticks"]], lr, ln)),
                        code, number(f[c["age_s"]], lr, ln)});
    }
  }
  const fs::path links_file = dir / "links.json";
  return {{"schema", "swarmsim.view/1"},
          {"name", metrics.value("scenario", s.name)},
          {"backend", metrics.value("backend", "")},
          {"run_status", metrics.contains("verdict") ? metrics["verdict"].value("status", "") : ""},
          {"tick_s", tick_s(s)},
          {"stride", stride},
          {"ticks", ticks},
          {"collision_distance", 2.0 * s.collision_radius_m},
          {"min_distance", metrics.value("min_distance", json(nullptr))},
          {"collisions", metrics.value("collisions", json::array())},
          {"sanity", metrics.contains("sanity") ? metrics["sanity"].value("events", json::array()) : json::array()},
          {"events", metrics.value("events", json::array())},
          {"links", fs::exists(links_file) ? read_json(links_file) : json::array()},
          {"link_record", record},
          {"t", times},
          {"drones", drones}};
}

}  // namespace swarmsim::cli
