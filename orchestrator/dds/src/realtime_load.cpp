#include "swarmsim/dds/realtime_load.hpp"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

#include "swarmsim/scenario/setup.hpp"

namespace swarmsim::dds {

namespace {

// The fraction of ticks on which a sender whose links have these send_every values publishes: some
// link carries tick k when k = phase (mod n) for one of them (docs/NETEM.md, Exchange). Over one
// period (their lcm), or at most the sum of 1/n when that period is long.
double publish_share(const std::set<std::int64_t>& every) {
  std::int64_t period = 1;
  for (std::int64_t n : every) {
    period = std::lcm(period, n);
    if (period > 100'000) {
      double sum = 0.0;
      for (std::int64_t m : every) sum += 1.0 / static_cast<double>(m);
      return std::min(1.0, sum);
    }
  }
  std::int64_t sends = 0;
  for (std::int64_t k = 0; k < period; ++k)
    sends += std::any_of(every.begin(), every.end(), [k](std::int64_t n) { return k % n == 0; });
  return static_cast<double>(sends) / static_cast<double>(period);
}

double vendor_factor(const std::string& vendor, const std::string& fast_transport) {
  double fast = kCycloneDeliveryOverDatagram * kFastOverCyclone;
  if (fast_transport == "udp-shm") fast *= kFastShmOverUdp;
  if (fast_transport == "tcp") fast *= kFastTcpOverUdp;
  if (vendor == "cyclone") return kCycloneDeliveryOverDatagram;
  if (vendor == "fast") return fast;
  if (vendor == "mixed") return 0.5 * (kCycloneDeliveryOverDatagram + fast);  // agents alternate
  throw std::invalid_argument("realtime load: unknown vendor '" + vendor + "'");
}

// Deliveries of one tick of n agents (docs/DDS.md section 9): ErrorState N (N + 1), SwarmState N + 1, Command 2 N.
double deliveries_per_tick(double n, double share) { return n * (n + 1.0) * share + (n + 1.0) + 2.0 * n; }

double load_of(double n, double share, double rate_hz, double cost_us, double cores) {
  return deliveries_per_tick(n, share) * rate_hz * cost_us * 1e-6 / cores;
}

LoadFit fit_of(double load) {
  return load <= kLoadHolds ? LoadFit::holds : load <= kLoadOver ? LoadFit::marginal : LoadFit::over;
}

const char* fit_name(LoadFit f) {
  switch (f) {
    case LoadFit::holds: return "expected to hold";
    case LoadFit::marginal: return "marginal: may not hold its rate";
    case LoadFit::over: return "over: the deliveries alone need more CPU than the cores have";
  }
  return "";
}

}  // namespace

RealtimeLoad estimate_realtime_load(const Scenario& s, const std::string& vendor, const std::string& fast_transport,
                                    double datagram_us, double cores) {
  if (!(datagram_us > 0.0) || !(cores > 0.0))
    throw std::invalid_argument(fmt::format("realtime load: datagram cost {} us and cores {} must be > 0", datagram_us, cores));
  RealtimeLoad l;
  const std::vector<std::size_t> flying = flying_indices(s);
  l.flying = static_cast<int>(flying.size());
  l.rate_hz = s.control_rate_hz;
  l.datagram_us = datagram_us;
  l.cores = cores;
  l.cost_us = datagram_us * vendor_factor(vendor, fast_transport);
  double share_sum = 0.0;
  for (std::size_t i : flying) {
    std::set<std::int64_t> every;
    for (std::size_t j : flying) {
      if (i == j) continue;
      const netem::LinkConfig& c = s.links.for_link(s.drones[i].id, s.drones[j].id);
      every.insert(std::max<std::int64_t>(1, static_cast<std::int64_t>(c.send_every)));
      l.range_limited = l.range_limited || c.range_m > 0.0;
    }
    share_sum += every.empty() ? 1.0 : publish_share(every);
  }
  l.error_state_share = flying.empty() ? 1.0 : share_sum / static_cast<double>(flying.size());
  const double n = static_cast<double>(l.flying);
  l.deliveries_per_tick = deliveries_per_tick(n, l.error_state_share);
  l.deliveries_per_s = l.deliveries_per_tick * l.rate_hz;
  l.load = load_of(n, l.error_state_share, l.rate_hz, l.cost_us, cores);
  l.fit = fit_of(l.load);
  return l;
}

std::string load_line(const RealtimeLoad& l) {
  std::string line = fmt::format(
      "real time: {} agents at {:g} Hz, {:.0f} DDS deliveries/s x {:.1f} us (a loopback datagram measured now, {:.1f} us, "
      "x {:.2f}) = {:.2f} CPU s/s on {:g} cores: load {:.2f}, {}",
      l.flying, l.rate_hz, l.deliveries_per_s, l.cost_us, l.datagram_us, l.cost_us / l.datagram_us,
      l.deliveries_per_s * l.cost_us * 1e-6, l.cores, l.load, fit_name(l.fit));
  if (l.error_state_share < 1.0) line += fmt::format(" (error states on {:.3g} of the ticks: send_every)", l.error_state_share);
  if (l.range_limited) line += " (links' range not counted: known only in flight)";
  return line;
}

std::vector<std::string> load_alternatives(const RealtimeLoad& l, const std::string& vendor) {
  std::vector<std::string> alt;
  alt.push_back("--time lockstep: the same run with sim time waiting for every delivery (slower than real time, nothing missed)");
  int most = 0;
  while (most < 100'000 && fit_of(load_of(most + 1, l.error_state_share, l.rate_hz, l.cost_us, l.cores)) == LoadFit::holds) ++most;
  alt.push_back(most >= 2 ? fmt::format("fewer drones: up to {} agents hold at this cost (load <= {:g})", most, kLoadHolds)
                          : std::string("fewer drones: not even 2 agents hold at this cost now (a busy machine?)"));
  if (vendor != "cyclone") {
    const double cyclone = l.load * kCycloneDeliveryOverDatagram / (l.cost_us / l.datagram_us);
    alt.push_back(fmt::format("--vendor cyclone: a Cyclone delivery costs less (load {:.2f})", cyclone));
  }
  if (!l.range_limited)
    alt.push_back("links' `range` (docs/NETEM.md, Exchange): a sender with no neighbour in range publishes nothing");
  const double half = load_of(l.flying, l.error_state_share / 2.0, l.rate_hz, l.cost_us, l.cores);
  alt.push_back(fmt::format("links' `send_every: 2` (docs/NETEM.md, Exchange): half the error states (load {:.2f})", half));
  return alt;
}

}  // namespace swarmsim::dds
