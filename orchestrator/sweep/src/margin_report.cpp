#include "swarmsim/sweep/margin_report.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <sstream>

#include <fmt/format.h>

namespace swarmsim::sweep {

int tol_decimals(double tol) {
  if (!(tol > 0.0) || !std::isfinite(tol) || tol >= 1.0) return 0;
  return std::min(15, int(std::ceil(-std::log10(tol) - 1e-12)));
}

namespace {

// |v| rounded to `decimals` places towards zero (up = false) or away from it (up = true), on the
// digits of its shortest fixed-point text.
std::string magnitude_rounded(double v, int decimals, bool up) {
  char buf[512];
  const auto r = std::to_chars(buf, buf + sizeof buf, std::fabs(v), std::chars_format::fixed);
  std::string t(buf, r.ptr);
  const auto dot = t.find('.');
  std::string whole = dot == std::string::npos ? t : t.substr(0, dot);
  std::string frac = dot == std::string::npos ? "" : t.substr(dot + 1);
  const bool dropped = frac.size() > std::size_t(decimals) &&
                       frac.find_first_not_of('0', std::size_t(decimals)) != std::string::npos;
  frac.resize(std::size_t(decimals), '0');
  std::string digits = whole + frac;
  if (up && dropped) {  // add one unit of the last place kept
    std::size_t i = digits.size();
    while (i > 0 && digits[i - 1] == '9') digits[--i] = '0';
    if (i == 0) digits.insert(digits.begin(), '1');
    else ++digits[i - 1];
  }
  std::string out = digits.substr(0, digits.size() - frac.size());
  std::string f = digits.substr(digits.size() - frac.size());
  while (!f.empty() && f.back() == '0') f.pop_back();
  if (!f.empty()) out += "." + f;
  return out;
}

std::string rounded(double v, int decimals, bool towards_plus_inf) {
  if (std::isnan(v)) return "";
  const bool negative = std::signbit(v) && v != 0.0;
  // Rounding towards +inf raises the magnitude of a positive value and lowers that of a negative one.
  const std::string m = magnitude_rounded(v, decimals, towards_plus_inf != negative);
  return negative && m != "0" ? "-" + m : m;
}

}  // namespace

std::string decimal_down(double v, int decimals) { return rounded(v, decimals, false); }
std::string decimal_up(double v, int decimals) { return rounded(v, decimals, true); }

std::string kind_name(MarginKind k) {
  switch (k) {
    case MarginKind::found: return "found";
    case MarginKind::at_or_below_lo: return "at_or_below_lo";
    case MarginKind::above_hi: return "above_hi";
  }
  return "";
}

namespace {

using nlohmann::json;

json exact(double v) { return std::isnan(v) ? json(nullptr) : json(v); }
json number_of(const std::string& text) { return text.empty() ? json(nullptr) : json(std::stod(text)); }

json counts_json(const RunCounts* c) {
  if (!c) return nullptr;
  return {{"runs", c->runs},
          {"ok", c->ok},
          {"collided", c->collided},
          {"unphysical", c->unphysical},
          {"incomplete", c->incomplete},
          {"failed", c->failed},
          {"beyond_actuator_limits", c->beyond_actuator_limits}};
}

std::string xml(const std::string& t) {
  std::string o;
  for (char c : t) o += c == '&' ? "&amp;" : c == '<' ? "&lt;" : c == '>' ? "&gt;" : std::string(1, c);
  return o;
}

std::string px(double v) { return fmt::format("{:.1f}", v); }

std::string cell(double v) { return std::isnan(v) ? std::string() : number_text(v); }

// A tick step of 1, 2 or 5 x 10^k giving about `n` steps over `span`.
double nice_step(double span, int n) {
  const double raw = span / n;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * p >= raw) return m * p;
  return 10.0 * p;
}

}  // namespace

nlohmann::json margin_json(const MarginReport& r) {
  const MarginOptions& o = r.options;
  const int d = tol_decimals(o.tol);
  json j;
  j["schema"] = "swarmsim.margin/2";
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
  j["confirm"] = o.confirm;
  j["counted"] = "each run once, by its verdict's status (failed > incomplete > unphysical > collided > ok); "
                 "safe = ok; beyond_actuator_limits: the runs with such an episode, whatever their status";
  j["grid"] = json::object();
  for (const Axis& a : r.axes) j["grid"][a.key] = a.values;
  j["points"] = json::array();
  for (const MarginPoint& p : r.points) {
    const MarginResult& m = p.result;
    json pj;
    pj["grid"] = json::object();
    for (std::size_t i = 0; i < r.axes.size(); ++i) pj["grid"][r.axes[i].key] = p.values[i];
    pj["kind"] = kind_name(m.kind);
    pj["safe"] = exact(m.safe);
    pj["unsafe"] = exact(m.unsafe);
    pj["safe_rounded_down"] = number_of(decimal_down(m.safe, d));
    pj["unsafe_rounded_up"] = number_of(decimal_up(m.unsafe, d));
    pj["counts_at_safe"] = counts_json(std::isnan(m.safe) ? nullptr : m.counts_at(m.safe));
    pj["counts_at_unsafe"] = counts_json(std::isnan(m.unsafe) ? nullptr : m.counts_at(m.unsafe));
    pj["runs"] = m.runs;
    pj["values"] = json::array();
    for (const ValueCounts& v : m.table) {
      json vj = counts_json(&v.counts);
      vj["value"] = v.value;
      pj["values"].push_back(vj);
    }
    pj["non_monotone"] = json::array();
    for (const NonMonotone& n : m.non_monotone)
      pj["non_monotone"].push_back({{"below", n.below},
                                    {"above", n.above},
                                    {"seed", n.seed ? json(*n.seed) : json(nullptr)},
                                    {"unsafe_below", n.unsafe_below},
                                    {"unsafe_above", n.unsafe_above},
                                    {"text", n.text}});
    if (m.confirmation) {
      const Confirmation& c = *m.confirmation;
      pj["confirmation"] = {{"value", c.value},
                            {"first_seed", c.first_seed},
                            {"counts", counts_json(&c.counts)},
                            {"p_unsafe", c.p_unsafe},
                            {"wilson95", {c.wilson95.lo, c.wilson95.hi}}};
    } else {
      pj["confirmation"] = nullptr;
    }
    pj["per_seed"] = json::array();
    for (const SeedMargin& s : m.per_seed)
      pj["per_seed"].push_back({{"seed", s.seed}, {"kind", kind_name(s.kind)}, {"safe", exact(s.safe)},
                                {"unsafe", exact(s.unsafe)}});
    j["points"].push_back(pj);
  }
  return j;
}

std::string margin_csv(const MarginReport& r) {
  const MarginOptions& o = r.options;
  const int d = tol_decimals(o.tol);
  std::ostringstream os;
  for (const Axis& a : r.axes) os << a.key << ",";
  os << "key,kind,safe,unsafe,safe_rounded_down,unsafe_rounded_up,decimals,tol,lo,hi,seeds,runs,non_monotone,"
        "unsafe_collided,unsafe_unphysical,unsafe_incomplete,unsafe_failed,unsafe_beyond_actuator_limits,"
        "safe_beyond_actuator_limits,confirm_runs,confirm_unsafe,confirm_p,confirm_lo95,confirm_hi95\n";
  for (const MarginPoint& p : r.points) {
    const MarginResult& m = p.result;
    for (double v : p.values) os << number_text(v) << ",";
    os << o.key << "," << kind_name(m.kind) << "," << cell(m.safe) << "," << cell(m.unsafe) << ","
       << decimal_down(m.safe, d) << "," << decimal_up(m.unsafe, d) << "," << d << "," << number_text(o.tol) << ","
       << number_text(o.lo) << "," << number_text(o.hi) << "," << o.seeds << "," << m.runs << ","
       << m.non_monotone.size();
    const RunCounts* u = std::isnan(m.unsafe) ? nullptr : m.counts_at(m.unsafe);
    const RunCounts* s = std::isnan(m.safe) ? nullptr : m.counts_at(m.safe);
    if (u)
      os << "," << u->collided << "," << u->unphysical << "," << u->incomplete << "," << u->failed << ","
         << u->beyond_actuator_limits;
    else
      os << ",,,,,";
    os << "," << (s ? std::to_string(s->beyond_actuator_limits) : "");
    if (m.confirmation) {
      const Confirmation& c = *m.confirmation;
      os << "," << c.counts.runs << "," << c.counts.unsafe() << "," << number_text(c.p_unsafe) << ","
         << number_text(c.wilson95.lo) << "," << number_text(c.wilson95.hi);
    } else {
      os << ",,,,,";
    }
    os << "\n";
  }
  return os.str();
}

std::string margin_svg(const MarginReport& r) {
  const MarginOptions& o = r.options;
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
  // y spans what is drawn: the brackets' ends, lo for a margin below it, hi for one above.
  double y0 = INFINITY, y1 = -INFINITY;
  for (const MarginPoint& p : r.points)
    for (double v : {p.result.safe, p.result.unsafe})
      if (!std::isnan(v)) y0 = std::min(y0, v), y1 = std::max(y1, v);
  if (!(y0 <= y1)) y0 = o.lo, y1 = o.hi;
  if (y1 - y0 <= 0) {
    const double h = std::max(o.tol, 0.05 * std::fabs(y0));
    y0 -= h, y1 += h;
  }
  const double step = nice_step(y1 - y0, 5);
  y0 = std::floor(y0 / step) * step;
  y1 = std::ceil(y1 / step) * step;
  const int tick_decimals = std::max(0, int(-std::floor(std::log10(step) + 1e-9)));
  const auto X = [&](double v) { return L + (v - x0) / (x1 - x0) * pw; };
  const auto Y = [&](double v) { return T + ph - (v - y0) / (y1 - y0) * ph; };
  const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2", "#17becf"};

  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H << "\" viewBox=\"0 0 " << W
    << " " << H << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  s << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s << "<text x=\"" << L << "\" y=\"22\" font-size=\"14\">" << xml(r.scenario) << ": smallest " << xml(o.key)
    << " that is not safe (any of " << o.seeds << " seeds), tol " << number_text(o.tol) << "</text>\n";
  s << "<rect x=\"" << L << "\" y=\"" << T << "\" width=\"" << pw << "\" height=\"" << ph
    << "\" fill=\"none\" stroke=\"black\"/>\n";
  const auto ticks = std::llround((y1 - y0) / step);
  for (long long k = 0; k <= ticks; ++k) {  // y ticks at the nice steps, x ticks at the grid values
    const double v = y0 + double(k) * step;
    s << "<line x1=\"" << L - 4 << "\" x2=\"" << L << "\" y1=\"" << px(Y(v)) << "\" y2=\"" << px(Y(v))
      << "\" stroke=\"black\"/><text class=\"ytick\" x=\"" << L - 6 << "\" y=\"" << px(Y(v) + 4)
      << "\" text-anchor=\"end\">" << fmt::format("{:.{}f}", v, tick_decimals) << "</text>\n";
  }
  if (!r.axes.empty())
    for (double v : r.axes[0].values)
      s << "<line x1=\"" << px(X(v)) << "\" x2=\"" << px(X(v)) << "\" y1=\"" << T + ph << "\" y2=\"" << T + ph + 4
        << "\" stroke=\"black\"/><text class=\"xtick\" x=\"" << px(X(v)) << "\" y=\"" << T + ph + 18
        << "\" text-anchor=\"middle\">" << number_text(v) << "</text>\n";
  s << "<text x=\"" << L + pw / 2 << "\" y=\"" << H - 18 << "\" text-anchor=\"middle\">"
    << xml(r.axes.empty() ? "" : r.axes[0].key) << "</text>\n";
  s << "<text transform=\"translate(20 " << T + ph / 2 << ") rotate(-90)\" text-anchor=\"middle\">" << xml(o.key)
    << " at which it is first not safe</text>\n";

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
        s << "<line class=\"bracket\" x1=\"" << px(x) << "\" x2=\"" << px(x) << "\" y1=\"" << px(Y(m.safe))
          << "\" y2=\"" << px(Y(m.unsafe)) << "\" stroke=\"" << c << "\" stroke-width=\"2\"/>\n";
        s << "<circle class=\"margin\" cx=\"" << px(x) << "\" cy=\"" << px(Y(m.unsafe)) << "\" r=\"4\" fill=\"" << c
          << "\"><title>" << xml(o.key) << ": safe at " << number_text(m.safe) << ", not at " << number_text(m.unsafe)
          << "</title></circle>\n";
        line += (line.empty() ? "" : " ") + px(x) + "," + px(Y(m.unsafe));
      } else {
        const bool up = m.kind == MarginKind::above_hi;
        const double y = Y(up ? m.safe : m.unsafe), h = up ? 10 : -10;
        s << "<path class=\"beyond\" d=\"M" << px(x - 6) << " " << px(y + h) << " L" << px(x + 6) << " " << px(y + h)
          << " L" << px(x) << " " << px(y) << " Z\" fill=\"none\" stroke=\"" << c << "\"><title>"
          << (up ? "safe up to hi" : "not safe at lo already") << "</title></path>\n";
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
  s << "<text x=\"" << L + pw + 12 << "\" y=\"" << T + ph - 4 << "\" font-size=\"10\">bar: [safe, unsafe] (values run)</text>\n";
  s << "</svg>\n";
  return s.str();
}

}  // namespace swarmsim::sweep
