#include "swarmsim/agent/exchange.hpp"

#include "swarmsim/scenario/setup.hpp"

namespace swarmsim::agent {

namespace {
bool limits(const netem::LinkConfig& c) { return c.range_m > 0.0 || c.send_every != 1.0; }
}  // namespace

Exchange::Exchange(const Scenario& s) : n_(s.drones.size()) {
  auto rule_of = [](const netem::LinkConfig& c) { return Rule{c.range_m * c.range_m, static_cast<std::int64_t>(c.send_every)}; };
  default_ = rule_of(s.links.default_link);
  limited_ = limits(s.links.default_link);
  for (const auto& [pair, c] : s.links.overrides) limited_ = limited_ || limits(c);
  if (!limited_) return;  // nothing per drone or pair
  phase_.assign(n_, 0);
  receivers_.resize(n_);
  const std::vector<std::size_t> flying = flying_indices(s);
  for (std::size_t f = 0; f < flying.size(); ++f) {
    phase_[flying[f]] = static_cast<std::int64_t>(f);
    for (std::size_t to : flying)
      if (to != flying[f]) receivers_[flying[f]].push_back(to);
  }
  if (s.links.overrides.empty()) return;
  per_pair_.assign(n_ * n_, default_);
  for (std::size_t i : flying)
    for (std::size_t j : flying)
      if (i != j) per_pair_[i * n_ + j] = rule_of(s.links.for_link(s.drones[i].id, s.drones[j].id));
}

bool Exchange::carries(std::size_t from, std::size_t to, std::int64_t k, const std::vector<Vec3>& rho_W) const {
  if (!limited_) return true;
  const Rule& r = rule(from, to);
  if ((k - phase_[from]) % r.every != 0) return false;
  return r.range2 == 0.0 || (rho_W[from] - rho_W[to]).squaredNorm() <= r.range2;
}

bool Exchange::publishes(std::size_t from, std::int64_t k, const std::vector<Vec3>& rho_W) const {
  if (!limited_) return true;
  for (std::size_t to : receivers_[from])
    if (carries(from, to, k, rho_W)) return true;
  return false;
}

}  // namespace swarmsim::agent
