#include "swarmsim/sweep/margin.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "swarmsim/sweep/grid.hpp"
#include "swarmsim/sweep/keys.hpp"

namespace swarmsim::sweep {

namespace {

enum class Status : std::uint8_t { ok, collided, unphysical, incomplete, failed };

// One run as the margin counts it: ok iff the verdict's safe(), else by the verdict's precedence.
struct Outcome {
  Status status = Status::ok;
  bool beyond_actuator_limits = false;
};

Outcome outcome_of(const RunResult& r) {
  const sim::RunVerdict& v = r.verdict;
  Outcome o;
  o.beyond_actuator_limits = v.beyond_actuator_limits > 0;
  if (r.safe()) return o;
  if (v.status == "failed") o.status = Status::failed;
  else if (!v.whole) o.status = Status::incomplete;
  else if (v.left_physics > 0) o.status = Status::unphysical;
  else o.status = Status::collided;  // not safe, whole, physical: it collided
  return o;
}

const char* status_name(Status s) {
  switch (s) {
    case Status::ok: return "ok";
    case Status::collided: return "collided";
    case Status::unphysical: return "unphysical";
    case Status::incomplete: return "incomplete";
    case Status::failed: return "failed";
  }
  return "?";
}

void count(RunCounts& c, const Outcome& o) {
  ++c.runs;
  switch (o.status) {
    case Status::ok: ++c.ok; break;
    case Status::collided: ++c.collided; break;
    case Status::unphysical: ++c.unphysical; break;
    case Status::incomplete: ++c.incomplete; break;
    case Status::failed: ++c.failed; break;
  }
  if (o.beyond_actuator_limits) ++c.beyond_actuator_limits;
}

struct Query {
  double value;
  std::size_t seed_index;  // run seed base.seed + seed_index
};

// Every (value, seed) run once; the table of what each gave.
class Evaluator {
 public:
  Evaluator(const Scenario& base, const MarginOptions& opt, const RunBatch& batch)
      : base_(base), opt_(opt), batch_(batch) {}

  // The outcome of each query, run now (throws if a run failed or a value is invalid).
  // Batches of at most kChunk runs: only their RunResults are held at once.
  std::vector<Outcome> run_now(const std::vector<Query>& qs) {
    constexpr std::size_t kChunk = 4096;
    std::vector<Outcome> out;
    for (std::size_t from = 0; from < qs.size(); from += kChunk) {
      const std::size_t n = std::min(kChunk, qs.size() - from);
      const std::vector<RunResult> rs = batch_(n, [&](std::size_t i) { return scenario_at(qs.at(from + i)); });
      if (rs.size() != n) throw std::logic_error("margin: the batch runner returned a wrong count");
      runs_ += rs.size();
      for (std::size_t i = 0; i < n; ++i) {
        const Query& q = qs[from + i];
        if (!rs[i].ok)
          throw std::runtime_error("run failed at " + opt_.key + "=" + number_text(q.value) + " seed " +
                                   std::to_string(seed(q.seed_index)) + ": " + rs[i].error);
        out.push_back(outcome_of(rs[i]));
      }
    }
    return out;
  }
  // Runs the queries not yet in the table (seed indices < seeds) and records them.
  void run(const std::vector<Query>& want) {
    std::vector<Query> qs;
    for (const Query& q : want) {
      auto& row = table_[q.value];
      row.resize(std::size_t(opt_.seeds));
      if (!row.at(q.seed_index)) {
        row[q.seed_index] = Outcome{};  // claimed: a query given twice runs once
        qs.push_back(q);
      }
    }
    const std::vector<Outcome> o = run_now(qs);
    for (std::size_t i = 0; i < qs.size(); ++i) table_[qs[i].value][qs[i].seed_index] = o[i];
  }
  void run_all_seeds(double v) {
    std::vector<Query> qs;
    for (std::size_t s = 0; s < std::size_t(opt_.seeds); ++s) qs.push_back({v, s});
    run(qs);
  }
  bool unsafe(double v, std::size_t s) const { return table_.at(v).at(s)->status != Status::ok; }
  const Outcome& at(double v, std::size_t s) const { return *table_.at(v).at(s); }
  std::vector<double> values() const {
    std::vector<double> v;
    for (const auto& [x, row] : table_) v.push_back(x);
    return v;
  }
  std::uint64_t seed(std::size_t i) const { return base_.seed + std::uint64_t(i); }
  std::size_t runs() const { return runs_; }

 private:
  Scenario scenario_at(const Query& q) const {
    Scenario s = base_;
    apply_key(s, opt_.key, q.value);
    s.seed = seed(q.seed_index);
    try {
      validate_run(s);
    } catch (const std::exception& e) {
      throw SweepError(opt_.key, "value " + number_text(q.value) + " is invalid: " + e.what());
    }
    return s;
  }
  const Scenario& base_;
  const MarginOptions& opt_;
  const RunBatch& batch_;
  std::map<double, std::vector<std::optional<Outcome>>> table_;  // value -> per seed index
  std::size_t runs_ = 0;
};

void check_options(const Scenario& base, const MarginOptions& o) {
  if (!std::isfinite(o.lo) || !std::isfinite(o.hi) || !(o.lo < o.hi))
    throw SweepError("--lo/--hi", "need finite lo < hi, got [" + number_text(o.lo) + ", " + number_text(o.hi) + "]");
  if (is_integer_key(o.key) && (o.lo != std::floor(o.lo) || o.hi != std::floor(o.hi)))
    throw SweepError("--lo/--hi", o.key + " takes whole numbers: give whole lo and hi, got [" + number_text(o.lo) +
                                      ", " + number_text(o.hi) + "]");
  if (!(o.tol > 0.0) || !std::isfinite(o.tol)) throw SweepError("--tol", "must be > 0, got " + number_text(o.tol));
  if (o.probes < 0) throw SweepError("--probe", "must be >= 0, got " + std::to_string(o.probes));
  if (o.confirm < 0) throw SweepError("--confirm", "must be >= 0, got " + std::to_string(o.confirm));
  if (o.seeds >= 1 && double(o.seeds) * double(o.probes + 2) > double(kMaxRuns))
    throw SweepError("--seeds", std::to_string(o.seeds) + " seeds x " + std::to_string(o.probes + 2) +
                                    " first values exceed the " + std::to_string(kMaxRuns) + " runs a margin may hold");
  if (std::size_t(o.confirm) > kMaxRuns)
    throw SweepError("--confirm", "at most " + std::to_string(kMaxRuns) + " runs, got " + std::to_string(o.confirm));
  // Key, seeds (the confirmation's too) and both ends are checked as a two-point sweep would check them.
  make_plan(base, {Axis{o.key, {o.lo, o.hi}}}, o.seeds + o.confirm);
}

std::string values_text(const std::string& key, double v) { return key + "=" + number_text(v); }

}  // namespace

const RunCounts* MarginResult::counts_at(double v) const {
  for (const ValueCounts& c : table)
    if (c.value == v) return &c.counts;
  return nullptr;
}

MarginResult find_margin(const Scenario& base, const MarginOptions& opt, const RunBatch& batch) {
  check_options(base, opt);
  Evaluator ev(base, opt, batch);
  const std::size_t S = std::size_t(opt.seeds);
  const bool integer = is_integer_key(opt.key);
  const double tol = integer ? std::max(opt.tol, 1.0) : opt.tol;
  // The midpoint of (a, b), a whole number for an integer key; nullopt if none lies strictly inside.
  const auto midpoint = [integer](double a, double b) -> std::optional<double> {
    const double m = integer ? std::floor(0.5 * (a + b)) : 0.5 * (a + b);
    return m > a && m < b ? std::optional<double>(m) : std::nullopt;
  };
  const auto open = [&](double a, double b) { return b - a > tol && midpoint(a, b); };

  // 1. lo, the probes and hi for every seed.
  std::vector<double> xs;
  for (int k = 0; k <= opt.probes + 1; ++k) {
    const double x = k == opt.probes + 1 ? opt.hi : opt.lo + (opt.hi - opt.lo) * k / (opt.probes + 1);
    xs.push_back(integer ? std::round(x) : x);
  }
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  {
    std::vector<Query> qs;
    for (std::size_t s = 0; s < S; ++s)
      for (double x : xs) qs.push_back({x, s});
    ev.run(qs);
  }

  // 2. Bisect every seed's first transition among them, all seeds' midpoints in one batch per step.
  struct Bracket {
    std::size_t seed;
    double safe, unsafe;
  };
  std::vector<Bracket> active;
  for (std::size_t s = 0; s < S; ++s) {
    const auto f = std::find_if(xs.begin(), xs.end(), [&](double x) { return ev.unsafe(x, s); });
    if (f != xs.begin() && f != xs.end()) active.push_back({s, *(f - 1), *f});
  }
  while (true) {
    std::vector<Query> qs;
    std::vector<std::size_t> which;
    for (std::size_t i = 0; i < active.size(); ++i)
      if (open(active[i].safe, active[i].unsafe)) {
        qs.push_back({*midpoint(active[i].safe, active[i].unsafe), active[i].seed});
        which.push_back(i);
      }
    if (qs.empty()) break;
    ev.run(qs);
    for (std::size_t k = 0; k < qs.size(); ++k) {
      Bracket& b = active[which[k]];
      (ev.unsafe(qs[k].value, b.seed) ? b.unsafe : b.safe) = qs[k].value;
    }
  }

  // 3. Every seed at every value any seed ran: the table the result and the monotonicity check read.
  {
    std::vector<Query> qs;
    for (double v : ev.values())
      for (std::size_t s = 0; s < S; ++s) qs.push_back({v, s});
    ev.run(qs);
  }
  const auto any_unsafe = [&](double v) {
    for (std::size_t s = 0; s < S; ++s)
      if (ev.unsafe(v, s)) return true;
    return false;
  };

  // 4. Over all seeds: the first run value where some seed is not safe, and the one before it; the
  //    bracket narrowed to tol with every seed at each midpoint (the table stays whole).
  MarginResult res;
  while (true) {
    const std::vector<double> vs = ev.values();
    const auto first = std::find_if(vs.begin(), vs.end(), any_unsafe);
    if (first == vs.end()) {
      res.kind = MarginKind::above_hi;
      res.safe = vs.back();
      res.unsafe = std::numeric_limits<double>::quiet_NaN();
      break;
    }
    if (first == vs.begin()) {
      res.kind = MarginKind::at_or_below_lo;
      res.safe = std::numeric_limits<double>::quiet_NaN();
      res.unsafe = *first;
      break;
    }
    res.kind = MarginKind::found;
    res.safe = *(first - 1);
    res.unsafe = *first;
    if (!open(res.safe, res.unsafe)) break;
    ev.run_all_seeds(*midpoint(res.safe, res.unsafe));
  }

  // 5. Per seed, the table's counts, and every fall of a seed's or of the count's unsafe runs.
  const std::vector<double> vs = ev.values();
  res.per_seed.resize(S);
  for (std::size_t s = 0; s < S; ++s) {
    SeedMargin& m = res.per_seed[s];
    m.seed = ev.seed(s);
    const auto first = std::find_if(vs.begin(), vs.end(), [&](double v) { return ev.unsafe(v, s); });
    if (first == vs.end()) {
      m.kind = MarginKind::above_hi;
      m.safe = vs.back();
    } else if (first == vs.begin()) {
      m.kind = MarginKind::at_or_below_lo;
      m.unsafe = *first;
    } else {
      m.kind = MarginKind::found;
      m.safe = *(first - 1);
      m.unsafe = *first;
    }
  }
  for (double v : vs) {
    ValueCounts row{v, {}};
    for (std::size_t s = 0; s < S; ++s) count(row.counts, ev.at(v, s));
    res.table.push_back(row);
  }
  for (std::size_t k = 0; k + 1 < vs.size(); ++k) {
    const double a = vs[k], b = vs[k + 1];
    for (std::size_t s = 0; s < S; ++s)
      if (ev.unsafe(a, s) && !ev.unsafe(b, s)) {
        NonMonotone n{a, b, ev.seed(s), 1, 0, ""};
        n.text = "seed " + std::to_string(ev.seed(s)) + " is not safe (" + status_name(ev.at(a, s).status) + ") at " +
                 values_text(opt.key, a) + " but safe at " + values_text(opt.key, b);
        res.non_monotone.push_back(n);
      }
    const std::int64_t ua = res.table[k].counts.unsafe(), ub = res.table[k + 1].counts.unsafe();
    if (ua > ub) {
      NonMonotone n{a, b, std::nullopt, ua, ub, ""};
      n.text = std::to_string(ua) + " of " + std::to_string(S) + " seeds not safe at " + values_text(opt.key, a) + ", " +
               std::to_string(ub) + " of " + std::to_string(S) + " at " + values_text(opt.key, b);
      res.non_monotone.push_back(n);
    }
  }

  // 6. The confirmation: fresh seeds at the safe value.
  if (opt.confirm > 0 && res.kind != MarginKind::at_or_below_lo) {
    std::vector<Query> qs;
    for (int i = 0; i < opt.confirm; ++i) qs.push_back({res.safe, S + std::size_t(i)});
    Confirmation c;
    c.value = res.safe;
    c.first_seed = ev.seed(S);
    for (const Outcome& o : ev.run_now(qs)) count(c.counts, o);
    c.p_unsafe = double(c.counts.unsafe()) / double(c.counts.runs);
    c.wilson95 = wilson_interval(c.counts.unsafe(), c.counts.runs);
    res.confirmation = c;
  }
  res.runs = ev.runs();
  return res;
}

}  // namespace swarmsim::sweep
