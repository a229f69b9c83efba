// swarmsim-bus-peer: a second process on the bus, for the multi-process tests and the latency bench.
//   echo:    once its endpoints matched the peer, announce Status ready, answer every ErrorState with a Command (id, tick = seq, f = p_e[0],
//            tau = v_e, stamp_wall_ns = receive time) until an ErrorState with seq < 0 or --timeout.
//   latency: spawn an echo peer (--peer-vendor), ping it at --rate Hz and print one-way latencies
//            (forward: ping stamp -> echo receive; back: echo receive -> reply receive; same host clock).
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <map>
#include <thread>

#include "swarmsim/bus/bus.hpp"
#include "swarmsim/bus/discovery.hpp"
#include "swarmsim/bus/wall_clock.hpp"

extern char** environ;

namespace {

using namespace swarmsim::bus;
using namespace std::chrono_literals;

struct Options {
  std::string vendor = "cyclone";
  std::string peer_vendor = "cyclone";
  int domain = 199;
  std::string partition = "bus_peer";
  int max_participants = 4;
  std::string qos = "lockstep";
  std::string fast_transport = "udp";
  double timeout_s = 30.0;
  double rate_hz = 200.0;
  int count = 2000;
};

BusConfig bus_config(const Options& o, const std::string& vendor) {
  BusConfig c;
  c.vendor = parse_vendor(vendor);
  c.domain_id = o.domain;
  c.partition = o.partition;
  c.max_participants = o.max_participants;
  c.qos = parse_qos_profile(o.qos);
  c.fast_transport = parse_fast_transport(o.fast_transport);
  return c;
}

StatusMsg status(const Participant& p, ProcessState state, std::uint64_t sent, std::uint64_t received) {
  StatusMsg s;
  s.kind = ProcessKind::agent;
  s.id = 1;
  s.run_id = p.config().partition;
  s.pid = static_cast<std::int32_t>(::getpid());
  s.vendor = p.vendor();
  s.participant_guid = p.guid();
  s.state = state;
  s.samples_sent = sent;
  s.samples_received = received;
  s.stamp_wall_ns = wall_clock_ns();
  return s;
}

int run_echo(const Options& o) {
  auto p = make_participant(bus_config(o, o.vendor));
  auto in = p->reader<ErrorStateMsg>();
  auto out = p->writer<CommandMsg>();
  auto st = p->writer<StatusMsg>();
  std::uint64_t sent = 0, received = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(o.timeout_s);
  // Ready only once both data endpoints have matched the other side (as the swarm's nodes do): replies
  // written before this writer knew the peer's reader would be lost (volatile durability).
  const auto match_for = std::chrono::duration_cast<std::chrono::nanoseconds>(deadline - std::chrono::steady_clock::now());
  if (!wait_matched({in.get(), out.get()}, 1, match_for)) {  // nobody came: as when no ErrorState comes
    st->write(status(*p, ProcessState::failed, 0, 0));
    return 2;
  }
  if (!st->write(status(*p, ProcessState::ready, 0, 0))) throw std::runtime_error("echo: Status write failed");
  std::vector<ErrorStateMsg> batch;
  bool stop = false;
  while (!stop && std::chrono::steady_clock::now() < deadline) {
    in->wait(100ms);
    batch.clear();
    in->take(batch);
    for (const ErrorStateMsg& m : batch) {
      ++received;
      if (m.seq < 0) {
        stop = true;
        break;
      }
      const CommandMsg reply{.id = m.id, .tick = m.seq, .f = m.p_e[0], .tau = m.v_e, .status = 0,
                             .stamp_wall_ns = wall_clock_ns()};
      if (out->write(reply)) ++sent;
    }
  }
  out->wait_acknowledged(1s);
  st->write(status(*p, stop ? ProcessState::done : ProcessState::failed, sent, received));
  st->wait_acknowledged(1s);
  return stop ? 0 : 2;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5);
  return v[std::min(i, v.size() - 1)];
}

int run_latency(const Options& o, const std::string& self) {
  auto p = make_participant(bus_config(o, o.vendor));
  auto ping = p->writer<ErrorStateMsg>();
  auto pong = p->reader<CommandMsg>();
  auto peers = p->reader<StatusMsg>();

  std::vector<std::string> args{self, "echo", "--vendor", o.peer_vendor, "--domain", std::to_string(o.domain),
                                "--partition", o.partition, "--max-participants", std::to_string(o.max_participants),
                                "--qos", o.qos, "--fast-transport", o.fast_transport,
                                "--timeout", std::to_string(o.count / o.rate_hz + 20.0)};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t child = 0;
  posix_spawn_file_actions_t fa;  // the peer must not inherit our DDS sockets (asio: no close-on-exec)
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addclosefrom_np(&fa, 3);
  const int spawned = posix_spawn(&child, self.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (spawned != 0) throw std::runtime_error("posix_spawn(" + self + ") failed");

  std::vector<StatusMsg> hello;
  const bool ready = wait_for_ids(*peers, {1}, hello, 20s).empty() && wait_matched({ping.get(), pong.get()}, 1, 20s);
  std::map<std::int64_t, std::int64_t> sent_at;
  std::vector<double> fwd_us, back_us, rtt_us;
  if (ready) {
    const auto period = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(1.0 / o.rate_hz));
    auto next = std::chrono::steady_clock::now();
    std::vector<CommandMsg> replies;
    const auto absorb = [&] {
      const std::int64_t now = wall_clock_ns();
      replies.clear();
      pong->take(replies);
      for (const CommandMsg& r : replies) {
        auto it = sent_at.find(r.tick);
        if (it == sent_at.end()) continue;
        fwd_us.push_back(1e-3 * static_cast<double>(r.stamp_wall_ns - it->second));
        back_us.push_back(1e-3 * static_cast<double>(now - r.stamp_wall_ns));
        rtt_us.push_back(1e-3 * static_cast<double>(now - it->second));
        sent_at.erase(it);
      }
    };
    for (int k = 0; k < o.count; ++k) {
      ErrorStateMsg m{.id = 1, .seq = k, .t_send = 0.005 * k, .stamp_wall_ns = wall_clock_ns()};
      sent_at[k] = m.stamp_wall_ns;
      ping->write(m);
      next += period;
      while (std::chrono::steady_clock::now() < next) {
        if (pong->wait(next - std::chrono::steady_clock::now())) absorb();
      }
    }
    const auto drain = std::chrono::steady_clock::now() + 1s;
    while (!sent_at.empty() && std::chrono::steady_clock::now() < drain)
      if (pong->wait(drain - std::chrono::steady_clock::now())) absorb();
  }
  ping->write(ErrorStateMsg{.id = 1, .seq = -1});
  ping->wait_acknowledged(1s);
  int child_status = 0;
  const auto reap_deadline = std::chrono::steady_clock::now() + 5s;
  while (waitpid(child, &child_status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > reap_deadline) {
      kill(child, SIGTERM);
      waitpid(child, &child_status, 0);
      break;
    }
    std::this_thread::sleep_for(10ms);
  }
  if (!ready) {
    std::fprintf(stderr, "latency: peer not discovered within 20 s (matched %s)\n",
                 matched_counts({ping.get(), pong.get()}).c_str());
    return 1;
  }
  std::printf("%-8s -> %-8s qos %-9s transport %-7s rate %6.1f Hz  sent %5d  answered %5zu  "
              "forward us median %7.1f p99 %7.1f  back us median %7.1f p99 %7.1f  rtt us median %7.1f p99 %7.1f\n",
              o.vendor.c_str(), o.peer_vendor.c_str(), o.qos.c_str(), o.fast_transport.c_str(), o.rate_hz, o.count,
              rtt_us.size(), percentile(fwd_us, 0.5), percentile(fwd_us, 0.99), percentile(back_us, 0.5),
              percentile(back_us, 0.99), percentile(rtt_us, 0.5), percentile(rtt_us, 0.99));
  return rtt_us.size() == static_cast<std::size_t>(o.count) ? 0 : 3;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"swarmsim bus peer: echo process and one-way latency bench"};
  Options o;
  app.require_subcommand(1);
  for (CLI::App* sub : {app.add_subcommand("echo", "answer ErrorState with Command until seq < 0"),
                        app.add_subcommand("latency", "spawn an echo peer and measure one-way latency")}) {
    sub->add_option("--vendor", o.vendor, "fast | cyclone | memory");
    sub->add_option("--domain", o.domain, "DDS domain id");
    sub->add_option("--partition", o.partition, "DDS partition");
    sub->add_option("--max-participants", o.max_participants, "participants in the domain");
    sub->add_option("--qos", o.qos, "lockstep | tcp-like | udp-like");
    sub->add_option("--fast-transport", o.fast_transport, "udp | udp-shm | tcp (Fast DDS only)");
    sub->add_option("--timeout", o.timeout_s, "echo: exit after this many seconds [s]");
    sub->add_option("--peer-vendor", o.peer_vendor, "latency: vendor of the echo peer");
    sub->add_option("--rate", o.rate_hz, "latency: ping rate [Hz]");
    sub->add_option("--count", o.count, "latency: pings to send");
  }
  CLI11_PARSE(app, argc, argv);
  try {
    if (app.got_subcommand("echo")) return run_echo(o);
    return run_latency(o, "/proc/self/exe");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "swarmsim-bus-peer: %s\n", e.what());
    return 1;
  }
}
