#include "swarmsim/sweep/margin_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

namespace swarmsim::sweep {

int tol_decimals(double tol) {
  if (!(tol > 0.0) || !std::isfinite(tol) || tol >= 1.0) return 0;
  return std::min(15, int(std::ceil(-std::log10(tol) - 1e-12)));
}

std::string rounded_text(double v, int decimals) {
  if (std::isnan(v)) return "";
  const double f = std::pow(10.0, decimals);
  return number_text(std::round(v * f) / f + 0.0);
}

std::string kind_name(MarginKind k) {
  switch (k) {
    case MarginKind::found: return "found";
    case MarginKind::at_or_below_lo: return "at_or_below_lo";
    case MarginKind::above_hi: return "above_hi";
  }
  return "";
}

namespace {

nlohmann::json rounded(double v, int d) {
  if (std::isnan(v)) return nullptr;
  const double f = std::pow(10.0, d);
  return std::round(v * f) / f + 0.0;
}

std::string xml(const std::string& t) {
  std::string o;
  for (char c : t) o += c == '&' ? "&amp;" : c == '<' ? "&lt;" : c == '>' ? "&gt;" : std::string(1, c);
  return o;
}

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", v);
  return b;
}

}  // namespace

nlohmann::json margin_json(const MarginReport& r) {
  const MarginOptions& o = r.options;
  const int d = tol_decimals(o.tol);
  nlohmann::json j;
  j["schema"] = "swarmsim.margin/1";
  j["scenario"] = r.scenario;
  j["scenario_file"] = r.scenario_file;
  j["set"] = r.sets;
  j["vary"] = o.key;
  j["lo"] = o.lo;
  j["hi"] = o.hi;
  j["tol"] = o.tol;
  j["decimals"] = d;
  j["probes"] = o.probes;
  j["seeds"] = {{"first", r.base_seed}, {"count", o.seeds}};
  j["grid"] = nlohmann::json::object();
  for (const Axis& a : r.axes) j["grid"][a.key] = a.values;
  j["points"] = nlohmann::json::array();
  for (const MarginPoint& p : r.points) {
    nlohmann::json pj;
    pj["grid"] = nlohmann::json::object();
    for (std::size_t i = 0; i < r.axes.size(); ++i) pj["grid"][r.axes[i].key] = p.values[i];
    pj["kind"] = kind_name(p.result.kind);
    pj["safe"] = rounded(p.result.safe, d);
    pj["collides"] = rounded(p.result.collides, d);
    pj["runs"] = p.result.runs;
    pj["non_monotone"] = p.result.violations;
    pj["per_seed"] = nlohmann::json::array();
    for (const SeedMargin& m : p.result.per_seed)
      pj["per_seed"].push_back({{"seed", m.seed}, {"kind", kind_name(m.kind)}, {"safe", rounded(m.safe, d)},
                                {"collides", rounded(m.collides, d)}});
    j["points"].push_back(pj);
  }
  return j;
}

std::string margin_csv(const MarginReport& r) {
  const MarginOptions& o = r.options;
  const int d = tol_decimals(o.tol);
  std::ostringstream os;
  for (const Axis& a : r.axes) os << a.key << ",";
  os << "key,kind,safe,collides,tol,lo,hi,seeds,runs,non_monotone\n";
  for (const MarginPoint& p : r.points) {
    for (double v : p.values) os << number_text(v) << ",";
    os << o.key << "," << kind_name(p.result.kind) << "," << rounded_text(p.result.safe, d) << ","
       << rounded_text(p.result.collides, d) << "," << number_text(o.tol) << "," << number_text(o.lo) << ","
       << number_text(o.hi) << "," << o.seeds << "," << p.result.runs << "," << p.result.violations.size() << "\n";
  }
  return os.str();
}

std::string margin_svg(const MarginReport& r) {
  const MarginOptions& o = r.options;
  const int d = tol_decimals(o.tol);
  constexpr double W = 720, H = 440, L = 80, R = 200, T = 40, B = 60;
  const double pw = W - L - R, ph = H - T - B;
  double x0 = 0, x1 = 1;
  if (!r.axes.empty() && !r.axes[0].values.empty()) {
    x0 = *std::min_element(r.axes[0].values.begin(), r.axes[0].values.end());
    x1 = *std::max_element(r.axes[0].values.begin(), r.axes[0].values.end());
  }
  if (x1 - x0 <= 0) x0 -= 0.5, x1 += 0.5;
  const double pad = 0.05 * (x1 - x0);
  x0 -= pad, x1 += pad;
  const auto X = [&](double v) { return L + (v - x0) / (x1 - x0) * pw; };
  const auto Y = [&](double v) { return T + ph - (v - o.lo) / (o.hi - o.lo) * ph; };
  const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2", "#17becf"};

  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H << "\" viewBox=\"0 0 " << W
    << " " << H << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  s << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s << "<text x=\"" << L << "\" y=\"22\" font-size=\"14\">" << xml(r.scenario) << ": smallest " << xml(o.key)
    << " that collides (any of " << o.seeds << " seeds), tol " << number_text(o.tol) << "</text>\n";
  s << "<rect x=\"" << L << "\" y=\"" << T << "\" width=\"" << pw << "\" height=\"" << ph
    << "\" fill=\"none\" stroke=\"black\"/>\n";
  for (int k = 0; k <= 4; ++k) {  // ticks: the interval in quarters, the grid values along x
    const double v = o.lo + (o.hi - o.lo) * k / 4.0;
    s << "<line x1=\"" << L - 4 << "\" x2=\"" << L << "\" y1=\"" << fmt(Y(v)) << "\" y2=\"" << fmt(Y(v))
      << "\" stroke=\"black\"/><text x=\"" << L - 6 << "\" y=\"" << fmt(Y(v) + 4) << "\" text-anchor=\"end\">"
      << number_text(v) << "</text>\n";
  }
  if (!r.axes.empty())
    for (double v : r.axes[0].values)
      s << "<line x1=\"" << fmt(X(v)) << "\" x2=\"" << fmt(X(v)) << "\" y1=\"" << T + ph << "\" y2=\"" << T + ph + 4
        << "\" stroke=\"black\"/><text x=\"" << fmt(X(v)) << "\" y=\"" << T + ph + 18 << "\" text-anchor=\"middle\">"
        << number_text(v) << "</text>\n";
  s << "<text x=\"" << L + pw / 2 << "\" y=\"" << H - 18 << "\" text-anchor=\"middle\">"
    << xml(r.axes.empty() ? "" : r.axes[0].key) << "</text>\n";
  s << "<text transform=\"translate(20 " << T + ph / 2 << ") rotate(-90)\" text-anchor=\"middle\">" << xml(o.key)
    << " at which it first collides</text>\n";

  // Series: points with the same values on every axis but the first.
  std::map<std::vector<double>, std::vector<const MarginPoint*>> series;
  for (const MarginPoint& p : r.points)
    series[std::vector<double>(p.values.begin() + std::min<std::size_t>(1, p.values.size()), p.values.end())].push_back(&p);
  int n = 0;
  for (const auto& [rest, pts] : series) {
    const char* c = colours[n % 8];
    std::string line;
    for (const MarginPoint* p : pts) {
      const double x = X(p->values.empty() ? 0.5 * (x0 + x1) : p->values[0]);
      const MarginResult& m = p->result;
      if (m.kind == MarginKind::found) {
        s << "<line class=\"bracket\" x1=\"" << fmt(x) << "\" x2=\"" << fmt(x) << "\" y1=\"" << fmt(Y(m.safe))
          << "\" y2=\"" << fmt(Y(m.collides)) << "\" stroke=\"" << c << "\" stroke-width=\"2\"/>\n";
        s << "<circle class=\"margin\" cx=\"" << fmt(x) << "\" cy=\"" << fmt(Y(m.collides)) << "\" r=\"4\" fill=\"" << c
          << "\"><title>" << xml(o.key) << " = " << rounded_text(m.collides, d) << "</title></circle>\n";
        line += (line.empty() ? "" : " ") + fmt(x) + "," + fmt(Y(m.collides));
      } else {
        const bool up = m.kind == MarginKind::above_hi;
        const double y = up ? T : T + ph, h = up ? 10 : -10;
        s << "<path class=\"beyond\" d=\"M" << fmt(x - 6) << " " << fmt(y + h) << " L" << fmt(x + 6) << " " << fmt(y + h)
          << " L" << fmt(x) << " " << fmt(y) << " Z\" fill=\"none\" stroke=\"" << c << "\"><title>"
          << (up ? "no collision up to hi" : "collides already at lo") << "</title></path>\n";
      }
    }
    if (line.find(' ') != std::string::npos)
      s << "<polyline points=\"" << line << "\" fill=\"none\" stroke=\"" << c << "\"/>\n";
    std::string label;
    for (std::size_t i = 1; i < r.axes.size(); ++i) label += (i > 1 ? ", " : "") + r.axes[i].key + " = " + number_text(rest[i - 1]);
    if (!label.empty())
      s << "<text x=\"" << L + pw + 12 << "\" y=\"" << T + 14 + 16 * n << "\" fill=\"" << c << "\">" << xml(label) << "</text>\n";
    ++n;
  }
  s << "<text x=\"" << L + pw + 12 << "\" y=\"" << T + ph - 4 << "\" font-size=\"10\">bar: [safe, collides]</text>\n";
  s << "</svg>\n";
  return s.str();
}

}  // namespace swarmsim::sweep
