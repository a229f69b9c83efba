#include "run_data.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "run_file.hpp"
#include "swarmsim/sim/verdict.hpp"
#include "swarmsim/scenario/load.hpp"
#include "swarmsim/scenario/setup.hpp"

namespace swarmsim::cli {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json read_json(const fs::path& p) {
  RunFile f(p, kMaxRunJsonBytes);
  try {
    return json::parse(f.read_all());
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
    throw RunDataError(fmt::format("{}:{}: '{}' is not a number", file.string(), line, std::string(v.substr(0, 40))));
  return x;
}

// Rounded for the page: 0.1 mm, 5 significant digits below 1 (a JSON number; a non-finite value is null,
// which the page shows as non-finite, never as a number).
json rounded(double v) {
  if (!std::isfinite(v)) return nullptr;
  const double scale = std::abs(v) < 1.0 ? 1e5 : 1e4;
  return std::round(v * scale) / scale;
}
json exact(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

std::int8_t read_code(std::string_view r) {
  static const char* kReads[] = {"fresh", "held", "predicted", "zeroed", "none"};
  for (std::int8_t i = 0; i < 5; ++i)
    if (r == kReads[i]) return i;
  return -1;
}

// metrics.json read key by key: each value must have the type the page and the export use, and an error
// names the file and the key path (e.g. "collisions[2].t_min").
struct Shape {
  const fs::path& file;

  [[noreturn]] void fail(const std::string& key, const std::string& what, const json& got) const {
    std::string text = got.dump();
    if (text.size() > 60) text = text.substr(0, 57) + "...";
    throw RunDataError(fmt::format("{}: {}: expected {}, got {}", file.string(), key, what, text));
  }
  const json& member(const json& obj, const std::string& at, const char* key) const {
    if (!obj.is_object()) fail(at.empty() ? "(top level)" : at, "an object", obj);
    const auto it = obj.find(key);
    if (it == obj.end()) throw RunDataError(fmt::format("{}: {}: missing", file.string(), join(at, key)));
    return *it;
  }
  static std::string join(const std::string& at, const char* key) { return at.empty() ? key : at + "." + key; }
  // A number, or null for a value that was not finite (NaN is written as null).
  json number_or_null(const json& v, const std::string& key) const {
    if (v.is_null()) return nullptr;
    if (!v.is_number()) fail(key, "a number", v);
    return v;
  }
  double finite(const json& v, const std::string& key) const {
    if (!v.is_number() || !std::isfinite(v.get<double>())) fail(key, "a finite number", v);
    return v.get<double>();
  }
  std::int64_t integer(const json& v, const std::string& key) const {
    if (!v.is_number_integer()) fail(key, "an integer", v);
    return v.get<std::int64_t>();
  }
  std::string string(const json& v, const std::string& key) const {
    if (!v.is_string()) fail(key, "a string", v);
    return v.get<std::string>();
  }
  const json& array(const json& v, const std::string& key) const {
    if (!v.is_array()) fail(key, "an array", v);
    return v;
  }
  json pair(const json& v, const std::string& key) const {
    if (!v.is_array() || v.size() != 2 || !v[0].is_number_integer() || !v[1].is_number_integer()) fail(key, "a pair of drone ids", v);
    return v;
  }
};

json collisions_of(const Shape& m, const json& metrics) {
  json out = json::array();
  const json& cs = m.array(m.member(metrics, "", "collisions"), "collisions");
  for (std::size_t i = 0; i < cs.size(); ++i) {
    const std::string at = fmt::format("collisions[{}]", i);
    out.push_back({{"pair", m.pair(m.member(cs[i], at, "pair"), at + ".pair")},
                   {"t", m.finite(m.member(cs[i], at, "t"), at + ".t")},
                   {"t_min", m.finite(m.member(cs[i], at, "t_min"), at + ".t_min")},
                   {"distance", m.number_or_null(m.member(cs[i], at, "distance"), at + ".distance")}});
  }
  return out;
}

json sanity_of(const Shape& m, const json& metrics) {
  json out = json::array();
  const json& es = m.array(m.member(m.member(metrics, "", "sanity"), "sanity", "events"), "sanity.events");
  for (std::size_t i = 0; i < es.size(); ++i) {
    const std::string at = fmt::format("sanity.events[{}]", i);
    out.push_back({{"event", m.string(m.member(es[i], at, "event"), at + ".event")},
                   {"id", m.integer(m.member(es[i], at, "id"), at + ".id")},
                   {"t", m.finite(m.member(es[i], at, "t"), at + ".t")},
                   {"ticks", m.integer(m.member(es[i], at, "ticks"), at + ".ticks")}});
  }
  return out;
}

// The processes' events of a dds run (absent inproc): event, and where they have them, t, id, process.
json events_of(const Shape& m, const json& metrics) {
  json out = json::array();
  if (!metrics.contains("events")) return out;
  const json& es = m.array(metrics["events"], "events");
  for (std::size_t i = 0; i < es.size(); ++i) {
    const std::string at = fmt::format("events[{}]", i);
    const json& e = es[i];
    json o = {{"event", m.string(m.member(e, at, "event"), at + ".event")}, {"t", nullptr}, {"id", nullptr}, {"process", ""}};
    if (e.contains("t") && !e["t"].is_null()) o["t"] = m.finite(e["t"], at + ".t");
    if (e.contains("id") && !e["id"].is_null()) o["id"] = m.integer(e["id"], at + ".id");
    if (e.contains("process")) o["process"] = m.string(e["process"], at + ".process");
    out.push_back(o);
  }
  return out;
}

// The run's verdict (docs/RESULTS.md), read as every consumer reads it.
json verdict_of(const fs::path& file, const json& metrics) {
  try {
    return sim::to_json(sim::verdict_from_json(metrics));
  } catch (const std::exception& e) {
    throw RunDataError(file.string() + ": " + e.what());
  }
}

json min_distance_of(const Shape& m, const json& metrics) {
  const json& md = m.member(metrics, "", "min_distance");
  if (md.is_null()) return nullptr;  // one drone
  return {{"pair", m.pair(m.member(md, "min_distance", "pair"), "min_distance.pair")},
          {"value", m.number_or_null(m.member(md, "min_distance", "value"), "min_distance.value")},
          {"t", m.number_or_null(m.member(md, "min_distance", "t"), "min_distance.t")}};
}

// The number of links (the page says whether there are any); each entry must be an object.
std::size_t link_count(const fs::path& file) {
  const json links = read_json(file);
  if (!links.is_array()) Shape{file}.fail("(top level)", "an array of links", links);
  for (std::size_t i = 0; i < links.size(); ++i)
    if (!links[i].is_object()) Shape{file}.fail(fmt::format("[{}]", i), "a link object", links[i]);
  return links.size();
}

}  // namespace

json read_run_data(const fs::path& dir, std::int64_t stride, bool for_export) {
  if (!fs::is_directory(dir)) throw RunDataError(dir.string() + ": not a results directory (no such directory)");
  const fs::path metrics_file = dir / "metrics.json";
  const json metrics = read_json(metrics_file);
  const Shape m{metrics_file};
  if (!metrics.is_object()) m.fail("(top level)", "an object", metrics);
  const std::int64_t ticks = m.integer(m.member(metrics, "", "ticks"), "ticks");
  if (ticks < 0) m.fail("ticks", "a count (>= 0)", metrics["ticks"]);
  Scenario s;
  {
    const fs::path file = dir / "scenario.yaml";
    RunFile f(file, kMaxScenarioFileBytes);
    try {
      s = load_scenario_string(f.read_all(), file.string());
    } catch (const ScenarioError& e) {
      throw RunDataError(e.what());
    }
  }
  const fs::path traj = dir / "trajectories.csv";
  if (!RunFile::present(traj))
    throw RunDataError(traj.string() + ": no such file (swarm view and swarm export read trajectories.csv: "
                                       "not a run made with --no-trajectories or an HDF5 trajectories format)");

  // trajectories.csv: rows tick by tick, every drone in scenario order; only the columns drawn.
  RunFile in(traj, 0);
  std::string line;
  if (!in.next_line(line)) throw RunDataError(traj.string() + ": empty");
  const std::string header_line = line;
  const std::vector<std::string_view> header = split(header_line);
  std::map<std::string, std::size_t> col;
  for (std::size_t c = 0; c < header.size(); ++c) col[std::string(header[c])] = c;
  for (const char* need : {"t", "id", "x", "y", "z"})
    if (!col.count(need)) throw RunDataError(traj.string() + ": column '" + need + "' missing");
  const bool has_pe = col.count("p_e_x") && col.count("p_e_y") && col.count("p_e_z");
  const bool has_q = for_export && col.count("qw") && col.count("qx") && col.count("qy") && col.count("qz");
  const std::size_t n = s.drones.size();
  if (stride <= 0) {  // from the rows the file has (with --trajectories-every K, a row per K ticks)
    RunFile count(traj, 0);
    std::int64_t lines = 0;
    for (std::string l; count.next_line(l);) ++lines;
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
  while (in.next_line(line)) {
    ++lineno;
    if (line.empty()) continue;
    const std::int64_t tick = row / static_cast<std::int64_t>(n);
    const std::size_t j = static_cast<std::size_t>(row % static_cast<std::int64_t>(n));
    ++row;
    if (tick % stride) continue;
    const std::vector<std::string_view> f = split(line);
    if (f.size() != header.size())
      throw RunDataError(fmt::format("{}:{}: {} fields, the header has {}", traj.string(), lineno, f.size(), header.size()));
    if (number(f[col["id"]], traj, lineno) != static_cast<double>(s.drones[j].id))
      throw RunDataError(fmt::format("{}:{}: drone {} where scenario.yaml has drone {} (rows in scenario order)", traj.string(), lineno,
                                     std::string(f[col["id"]].substr(0, 20)), s.drones[j].id));
    if (j == 0) {
      const double tj = number(f[col["t"]], traj, lineno);
      if (!std::isfinite(tj)) throw RunDataError(fmt::format("{}:{}: t is not finite", traj.string(), lineno));
      t.push_back(tj);
    }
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
    throw RunDataError(fmt::format("{}: {} rows are not whole ticks of {} drones", traj.string(), row, n));

  // The page gets positions rounded (a smaller page); the export every value as recorded.
  const auto value = for_export ? exact : rounded;
  json drones = json::array();
  for (std::size_t j = 0; j < n; ++j) {
    auto arr = [&](const std::vector<double>& v) {
      json a = json::array();
      for (double x : v) a.push_back(value(x));
      return a;
    };
    json d = {{"id", s.drones[j].id}, {"kind", is_flying(s.drones[j]) ? "flying" : "virtual"},
              {"x", arr(series[j].x)}, {"y", arr(series[j].y)}, {"z", arr(series[j].z)},
              {"pe", has_pe ? arr(series[j].pe) : json(nullptr)}};
    if (has_q) {
      json q = json::array();  // full precision: attitudes are for export
      for (std::size_t k = 0; k < series[j].qw.size(); ++k)
        q.push_back({exact(series[j].qw[k]), exact(series[j].qx[k]), exact(series[j].qy[k]), exact(series[j].qz[k])});
      d["q"] = q;
    }
    if (has_pe && for_export) {
      json e = json::array();  // full precision, for export
      for (std::size_t k = 0; k < series[j].pex.size(); ++k) e.push_back({exact(series[j].pex[k]), exact(series[j].pey[k]), exact(series[j].pez[k])});
      d["pe_xyz"] = e;
    }
    drones.push_back(d);
  }
  json times = json::array();
  for (double x : t) times.push_back(x);

  // link_record.csv (optional): [from, to, k, ticks, read code, age_s] rows.
  json record = nullptr;
  if (const fs::path lr = dir / "link_record.csv"; RunFile::present(lr)) {
    RunFile rin(lr, 0);
    std::string head;
    if (!rin.next_line(head)) throw RunDataError(lr.string() + ": empty");
    const std::vector<std::string_view> h = split(head);
    std::map<std::string, std::size_t> c;
    for (std::size_t i = 0; i < h.size(); ++i) c[std::string(h[i])] = i;
    for (const char* need : {"from", "to", "k", "ticks", "read", "age_s"})
      if (!c.count(need)) throw RunDataError(lr.string() + ": column '" + need + "' missing");
    record = json::array();
    std::size_t ln = 1;
    while (rin.next_line(line)) {
      ++ln;
      if (line.empty()) continue;
      const std::vector<std::string_view> f = split(line);
      if (f.size() != h.size()) throw RunDataError(fmt::format("{}:{}: wrong number of fields", lr.string(), ln));
      const std::int8_t code = read_code(f[c["read"]]);
      if (code < 0) throw RunDataError(fmt::format("{}:{}: unknown read '{}'", lr.string(), ln, std::string(f[c["read"]].substr(0, 40))));
      auto count = [&](const char* key) {
        const double v = number(f[c[key]], lr, ln);
        if (!(v >= 0 && v < 9e15 && v == std::floor(v))) throw RunDataError(fmt::format("{}:{}: {} is not a count", lr.string(), ln, key));
        return static_cast<std::int64_t>(v);
      };
      record.push_back({count("from"), count("to"), count("k"), count("ticks"), code, exact(number(f[c["age_s"]], lr, ln))});
    }
  }
  const fs::path links_file = dir / "links.json";
  json name = s.name, backend = "";
  if (metrics.contains("scenario")) name = m.string(metrics["scenario"], "scenario");
  if (metrics.contains("backend")) backend = m.string(metrics["backend"], "backend");
  return {{"schema", "swarmsim.view/1"},
          {"name", name},
          {"backend", backend},
          {"verdict", verdict_of(metrics_file, metrics)},
          {"tick_s", tick_s(s)},
          {"stride", stride},
          {"ticks", ticks},
          {"collision_distance", 2.0 * s.collision_radius_m},
          {"min_distance", min_distance_of(m, metrics)},
          {"collisions", collisions_of(m, metrics)},
          {"sanity", sanity_of(m, metrics)},
          {"events", events_of(m, metrics)},
          {"links", RunFile::present(links_file) ? link_count(links_file) : 0},
          {"link_record", record},
          {"t", times},
          {"drones", drones}};
}

}  // namespace swarmsim::cli
