#include "swarmsim/netem/presets.hpp"

#include <cmath>
#include <stdexcept>

namespace swarmsim::netem {

namespace {
// Common to the thesis presets: the same Bluetooth network bridged by the host (4.2.3).
LinkConfig thesis_common() {
  LinkConfig c;
  c.startup = {3.0, 0.5};           // "extremely poor when just initiated" (ours: 3 s, 50 %)
  c.random_dropouts = {0.05, 0.25}; // "for some time instants ... lost" (ours: 1 per 20 s, 0.25 s)
  c.quant = {0.001, 0.001};         // "int16 data type" (ours: 1 mm, 1 mm/s per LSB)
  c.initial = Initial::preroll;
  return c;
}

LinkConfig thesis_tcp() {
  LinkConfig c = thesis_common();
  c.mode = Mode::reliable_fifo;
  c.delay_s = 0.25;                          // measured "0.2 - 0.3 seconds", "constant"
  c.jitter.dist = JitterDist::uniform;       // ours: below one 5 ms tick, keeps one sample per tick
  c.jitter.a_s = 0.0;
  c.jitter.b_s = 0.004;
  c.service_rate_hz = 0.0;                   // ours: a stall drains at once (delay stays constant)
  c.rto_s = 0.2;                             // ours: Linux's minimum TCP RTO
  c.stale = StalePolicy::zero;               // measured: "a received value equal to zero"
  return c;
}

LinkConfig thesis_tcp_backlog() {
  LinkConfig c = thesis_tcp();
  c.service_rate_hz = 200.0;  // measured: "processing packages ... at 200Hz"
  c.backlog_s = 2.0;          // measured: "two full seconds" of delay = backlog / service rate
  return c;
}

LinkConfig thesis_udp() {
  LinkConfig c = thesis_common();
  c.mode = Mode::best_effort;
  c.delay_s = 0.05;                          // ping "usually ... about 50 milliseconds"
  c.jitter.dist = JitterDist::lognormal;     // "time-varying time delay"; ours: median 20 ms,
  c.jitter.mu_log = std::log(0.02);          // p99 0.02 e^2.33 = 0.2 s ~ ping "outliers just
  c.jitter.sigma_log = 1.0;                  // above 200 milliseconds"
  c.drift = 0.1;                             // "stretched over a significantly longer time" (ours)
  c.loss = 0.02;                             // ours: UDP has no retransmission
  c.stale = StalePolicy::hold;               // ours: Figure 4.11 shows a continuous stretched curve
  return c;
}
}  // namespace

const std::vector<std::string>& preset_names() {
  static const std::vector<std::string> names = {"ideal", "thesis-tcp", "thesis-tcp-backlog",
                                                 "thesis-udp"};
  return names;
}

LinkConfig preset(std::string_view name) {
  LinkConfig c;
  if (name == "ideal") c = LinkConfig{};  // never stale: no loss, no delay
  else if (name == "thesis-tcp") c = thesis_tcp();
  else if (name == "thesis-tcp-backlog") c = thesis_tcp_backlog();
  else if (name == "thesis-udp") c = thesis_udp();
  else {
    std::string list;
    for (const auto& n : preset_names()) list += (list.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown link preset '" + std::string(name) + "' (one of: " + list + ")");
  }
  c.preset = std::string(name);
  return c;
}

}  // namespace swarmsim::netem
