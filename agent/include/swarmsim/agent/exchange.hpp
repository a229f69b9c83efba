#pragma once
// Range- and rate-limited exchange (the links' `range` and `send_every`, docs/NETEM.md "Exchange"):
// which directed links carry the sender's error state of tick k. Decided at the sender, from the
// scenario and the true positions of tick k (the plant's SwarmState of tick k, which every agent
// takes): the same decision in inproc, lockstep and the collector's replay. A sample a link does not
// carry is never sent on it: the receiver reads what its stale policy says, as after a loss.
#include <cstdint>
#include <vector>

#include "swarmsim/core/types.hpp"
#include "swarmsim/scenario/scenario.hpp"

namespace swarmsim::agent {

class Exchange {
 public:
  explicit Exchange(const Scenario& s);

  // False when every link has range 0 and send_every 1: every link carries every sample.
  bool limited() const { return limited_; }
  // Whether the link from -> to (indices into s.drones, both flying) carries from's sample of tick
  // k: k = phase(from) (mod send_every), and |rho_W[from] - rho_W[to]| <= range unless range is 0.
  // rho_W: the true positions of tick k [m, W], scenario order (virtual entries unused).
  bool carries(std::size_t from, std::size_t to, std::int64_t k, const std::vector<Vec3>& rho_W) const;
  // Whether `from` publishes at tick k: some link from it carries the sample.
  bool publishes(std::size_t from, std::int64_t k, const std::vector<Vec3>& rho_W) const;

 private:
  struct Rule {
    double range2 = 0.0;    // range^2 [m^2]; 0 = unlimited
    std::int64_t every = 1;
  };
  const Rule& rule(std::size_t from, std::size_t to) const {
    return per_pair_.empty() ? default_ : per_pair_[from * n_ + to];
  }
  std::size_t n_ = 0;
  bool limited_ = false;
  Rule default_;
  std::vector<Rule> per_pair_;               // n x n, from-major; only with overrides
  std::vector<std::int64_t> phase_;          // flying index of each drone (scenario order)
  std::vector<std::vector<std::size_t>> receivers_;  // flying receivers of each flying sender
};

}  // namespace swarmsim::agent
