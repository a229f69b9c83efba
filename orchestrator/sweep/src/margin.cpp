#include "swarmsim/sweep/margin.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "swarmsim/sweep/grid.hpp"
#include "swarmsim/sweep/keys.hpp"

namespace swarmsim::sweep {

namespace {

struct Query {
  double value;
  std::size_t seed_index;
};

class Evaluator {
 public:
  Evaluator(const Scenario& base, const MarginOptions& opt, const RunBatch& batch)
      : base_(base), opt_(opt), batch_(batch) {}

  // Whether each query's run collides (throws if a run failed or a value is invalid).
  std::vector<bool> collides(const std::vector<Query>& qs) {
    std::vector<Scenario> runs;
    for (const Query& q : qs) runs.push_back(scenario_at(q));
    const std::vector<RunResult> rs = batch_(runs);
    if (rs.size() != runs.size()) throw std::logic_error("margin: the batch runner returned a wrong count");
    runs_ += rs.size();
    std::vector<bool> out;
    for (std::size_t i = 0; i < rs.size(); ++i) {
      if (!rs[i].ok)
        throw std::runtime_error("run failed at " + opt_.key + "=" + number_text(qs[i].value) + " seed " +
                                 std::to_string(seed(qs[i].seed_index)) + ": " + rs[i].error);
      out.push_back(rs[i].collided());
    }
    return out;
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
  std::size_t runs_ = 0;
};

void check_options(const Scenario& base, const MarginOptions& o) {
  if (!std::isfinite(o.lo) || !std::isfinite(o.hi) || !(o.lo < o.hi))
    throw SweepError("--lo/--hi", "need finite lo < hi, got [" + number_text(o.lo) + ", " + number_text(o.hi) + "]");
  if (!(o.tol > 0.0) || !std::isfinite(o.tol)) throw SweepError("--tol", "must be > 0, got " + number_text(o.tol));
  if (o.probes < 0) throw SweepError("--probe", "must be >= 0, got " + std::to_string(o.probes));
  // Key, seeds and both ends are checked as a two-point sweep would check them.
  make_plan(base, {Axis{o.key, {o.lo, o.hi}}}, o.seeds);
}

}  // namespace

MarginResult find_margin(const Scenario& base, const MarginOptions& opt, const RunBatch& batch) {
  check_options(base, opt);
  Evaluator ev(base, opt, batch);
  const std::size_t S = std::size_t(opt.seeds);
  MarginResult res;
  res.per_seed.resize(S);

  // 1. lo, the probes and hi for every seed.
  std::vector<double> xs;
  for (int k = 0; k <= opt.probes + 1; ++k) xs.push_back(opt.lo + (opt.hi - opt.lo) * k / (opt.probes + 1));
  xs.back() = opt.hi;
  std::vector<Query> qs;
  for (std::size_t s = 0; s < S; ++s)
    for (double x : xs) qs.push_back({x, s});
  const std::vector<bool> c = ev.collides(qs);
  std::vector<std::size_t> active;
  for (std::size_t s = 0; s < S; ++s) {
    SeedMargin& m = res.per_seed[s];
    m.seed = ev.seed(s);
    const auto at = [&](std::size_t k) { return bool(c[s * xs.size() + k]); };
    for (std::size_t k = 0; k + 1 < xs.size(); ++k)
      if (at(k))
        for (std::size_t j = k + 1; j < xs.size(); ++j)
          if (!at(j)) {
            res.violations.push_back("seed " + std::to_string(m.seed) + " collides at " + opt.key + "=" +
                                     number_text(xs[k]) + " but not at " + opt.key + "=" + number_text(xs[j]));
            k = xs.size();  // one sentence per seed
            break;
          }
    std::size_t first = xs.size();
    for (std::size_t k = 0; k < xs.size() && first == xs.size(); ++k)
      if (at(k)) first = k;
    if (first == 0) {
      m.kind = MarginKind::at_or_below_lo;
      m.collides = opt.lo;
    } else if (first == xs.size()) {
      m.kind = MarginKind::above_hi;
      m.safe = opt.hi;
    } else {
      m.kind = MarginKind::found;
      m.safe = xs[first - 1];
      m.collides = xs[first];
      active.push_back(s);
    }
  }

  // 2. Bisect every seed's first bracket, all seeds' midpoints in one batch per step.
  while (true) {
    std::vector<std::size_t> open;
    for (std::size_t s : active) {
      const SeedMargin& m = res.per_seed[s];
      const double mid = 0.5 * (m.safe + m.collides);
      // Open while wider than tol and while a midpoint lies strictly inside (a bracket one ulp wide has none).
      if (m.collides - m.safe > opt.tol && mid > m.safe && mid < m.collides) open.push_back(s);
    }
    if (open.empty()) break;
    qs.clear();
    for (std::size_t s : open) qs.push_back({0.5 * (res.per_seed[s].safe + res.per_seed[s].collides), s});
    const std::vector<bool> mid = ev.collides(qs);
    for (std::size_t k = 0; k < open.size(); ++k) {
      SeedMargin& m = res.per_seed[open[k]];
      (mid[k] ? m.collides : m.safe) = qs[k].value;
    }
  }

  // 3. Any seed: the smallest per-seed threshold.
  const bool any_below = std::any_of(res.per_seed.begin(), res.per_seed.end(),
                                     [](const SeedMargin& m) { return m.kind == MarginKind::at_or_below_lo; });
  if (any_below) {
    res.kind = MarginKind::at_or_below_lo;
    res.collides = opt.lo;
  } else if (active.empty()) {
    res.kind = MarginKind::above_hi;
    res.safe = opt.hi;
  } else {
    res.kind = MarginKind::found;
    for (std::size_t s : active) {
      const SeedMargin& m = res.per_seed[s];
      if (!(m.collides >= res.collides)) res.collides = m.collides;
      if (!(m.safe >= res.safe)) res.safe = m.safe;
    }
    // 4. Under the assumption no seed collides at the overall safe value: check it.
    qs.clear();
    for (std::size_t s = 0; s < S; ++s)
      if (!(res.per_seed[s].kind == MarginKind::found && res.per_seed[s].safe == res.safe)) qs.push_back({res.safe, s});
    const std::vector<bool> v = qs.empty() ? std::vector<bool>{} : ev.collides(qs);
    for (std::size_t k = 0; k < qs.size(); ++k)
      if (v[k]) {
        const SeedMargin& m = res.per_seed[qs[k].seed_index];
        res.violations.push_back("seed " + std::to_string(m.seed) + " collides at " + opt.key + "=" +
                                 number_text(res.safe) + " but not at " + opt.key + "=" + number_text(m.safe));
      }
  }
  res.runs = ev.runs();
  return res;
}

}  // namespace swarmsim::sweep
