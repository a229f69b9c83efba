// Two processes on the bus (real RTPS over UDPv4 on loopback, no intra-process shortcut): this process
// talks to a swarmsim-bus-peer echo child, for every vendor pair (domains 180..183), and Fast DDS to
// Fast DDS over the TCPv4 transport (domain 185).
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "bus_scenarios.hpp"

extern char** environ;

using namespace swarmsim::bus;
using namespace swarmsim::bus::test;

namespace {

// Spawns the echo peer; reaps it (SIGTERM after a bounded wait) when destroyed.
class EchoChild {
 public:
  EchoChild(Vendor v, int domain, const std::string& partition, FastTransport t, double timeout_s = 20) {
    std::vector<std::string> args{SWARMSIM_BUS_PEER, "echo", "--vendor", to_string(v), "--domain",
                                  std::to_string(domain), "--partition", partition, "--timeout", std::to_string(timeout_s),
                                  "--fast-transport", to_string(t)};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    // The child must not inherit this process's DDS sockets (asio opens them without close-on-exec).
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addclosefrom_np(&fa, 3);
    if (posix_spawn(&pid_, SWARMSIM_BUS_PEER, &fa, nullptr, argv.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&fa);
  }
  ~EchoChild() {
    if (pid_ > 0 && exit_code(5s) < 0) {
      kill(pid_, SIGTERM);
      waitpid(pid_, nullptr, 0);
    }
  }
  pid_t pid() const { return pid_; }
  // The child's exit code, or -1 if it has not exited within the timeout.
  int exit_code(std::chrono::nanoseconds timeout) {
    if (reaped_) return code_;
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    int status = 0;
    while (waitpid(pid_, &status, WNOHANG) == 0) {
      if (std::chrono::steady_clock::now() >= deadline) return -1;
      std::this_thread::sleep_for(5ms);
    }
    reaped_ = true;
    code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
    return code_;
  }

 private:
  pid_t pid_ = -1;
  bool reaped_ = false;
  int code_ = -1;
};

// One socket of a process, from /proc/net/{tcp,udp}: protocol, local and remote port, TCP state.
struct Socket {
  std::string protocol;  // "tcp" | "udp" (IPv4 and IPv6 alike)
  unsigned local_port = 0, remote_port = 0;
  int state = 0;  // TCP: 1 ESTABLISHED, 10 LISTEN
};

// Every TCP/UDP socket `pid` holds: its fds' "socket:[INODE]" looked up in /proc/net/{tcp,tcp6,udp,udp6}.
std::vector<Socket> sockets_of(pid_t pid) {
  std::set<std::string> inodes;
  std::error_code ec;
  for (const auto& fd : std::filesystem::directory_iterator("/proc/" + std::to_string(pid) + "/fd", ec)) {
    const std::string target = std::filesystem::read_symlink(fd.path(), ec).string();
    if (target.rfind("socket:[", 0) == 0) inodes.insert(target.substr(8, target.size() - 9));
  }
  std::vector<Socket> out;
  for (const char* table : {"tcp", "tcp6", "udp", "udp6"}) {
    std::ifstream f(std::string("/proc/net/") + table);
    std::string line;
    std::getline(f, line);  // header
    while (std::getline(f, line)) {
      std::istringstream row(line);
      std::string slot, local, remote, state, queues, timer, retransmits, uid, timeout, inode;
      row >> slot >> local >> remote >> state >> queues >> timer >> retransmits >> uid >> timeout >> inode;
      if (!inodes.count(inode)) continue;
      const auto port = [](const std::string& a) { return static_cast<unsigned>(std::stoul(a.substr(a.find(':') + 1), nullptr, 16)); };
      out.push_back({std::string(table).substr(0, 3), port(local), port(remote), std::stoi(state, nullptr, 16)});
    }
  }
  return out;
}

// True once `pid` listens on TCP `port` (polled until the timeout).
bool wait_listening(pid_t pid, unsigned port, std::chrono::nanoseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    for (const Socket& s : sockets_of(pid))
      if (s.protocol == "tcp" && s.state == 10 && s.local_port == port) return true;
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(5ms);
  }
}

// Over TCP the child holds no UDP socket at all, listens on 7410 + 250 d + 2 k for an index k below
// max_participants (docs/BUS.md), and has an established connection.
void check_tcp_only(pid_t pid, int domain, int max_participants) {
  const std::vector<Socket> sockets = sockets_of(pid);
  int udp = 0, established = 0, listening_at_index = 0;
  for (const Socket& s : sockets) {
    INFO(s.protocol << " local " << s.local_port << " remote " << s.remote_port << " state " << s.state);
    if (s.protocol == "udp") ++udp;
    if (s.protocol == "tcp" && s.state == 1) ++established;
    const long offset = static_cast<long>(s.local_port) - (7410 + 250L * domain);
    if (s.protocol == "tcp" && s.state == 10 && offset >= 0 && offset % 2 == 0 && offset / 2 < max_participants)
      ++listening_at_index;
  }
  CHECK(udp == 0);
  CHECK(listening_at_index == 1);
  CHECK(established >= 1);
}

// This process's participant p against the echo child: hello, 50 answers in order and bit for bit, bye.
void echo_exchange(Participant& p, Vendor theirs, EchoChild& child) {
  const BusConfig& c = p.config();
  const int domain = c.domain_id;
  const FastTransport t = c.fast_transport;
  auto out = p.writer<ErrorStateMsg>();
  auto in = p.reader<CommandMsg>();
  auto status = p.reader<StatusMsg>();
  REQUIRE(child.pid() > 0);

  // "Who is here": the child's transient-local Status names its pid, vendor and participant GUID.
  std::vector<StatusMsg> hello;
  REQUIRE(wait_for_ids(*status, {1}, hello, kDiscoveryTimeout).empty());
  CHECK(hello.front().pid == child.pid());
  CHECK(hello.front().vendor == theirs);
  CHECK(hello.front().state == ProcessState::ready);
  CHECK(hello.front().participant_guid.size() == 32);
  CHECK(hello.front().participant_guid != p.guid());
  if (!wait_matched({out.get(), in.get()}, 1, kDiscoveryTimeout))
    FAIL("not matched: " << matched_counts({out.get(), in.get()}));

  constexpr int kCount = 50;
  std::vector<ErrorStateMsg> sent;
  for (int k = 0; k < kCount; ++k) {
    ErrorStateMsg m = sample_error_state(k);
    m.id = 1;
    m.seq = k;
    sent.push_back(m);
    REQUIRE(out->write(m));
  }
  const std::vector<CommandMsg> replies = collect(*in, kCount);
  REQUIRE(replies.size() == static_cast<std::size_t>(kCount));
  bool exact = true;
  for (int k = 0; k < kCount; ++k) {
    const CommandMsg& r = replies[static_cast<std::size_t>(k)];
    const ErrorStateMsg& s = sent[static_cast<std::size_t>(k)];
    exact = exact && r.tick == k && same_bits(r.f, s.p_e[0]) && same_bits(r.tau, s.v_e);
  }
  CHECK(exact);  // in order, and the doubles made the round trip bit for bit
  if (t == FastTransport::tcp) check_tcp_only(child.pid(), domain, c.max_participants);

  REQUIRE(out->write(ErrorStateMsg{.id = 1, .seq = -1}));
  CHECK(child.exit_code(kDeliveryTimeout) == 0);
  std::vector<StatusMsg> bye;
  collect(*status, 1).swap(bye);
  REQUIRE(bye.size() == 1);
  CHECK(bye.front().state == ProcessState::done);
  CHECK(bye.front().samples_received == static_cast<std::uint64_t>(kCount + 1));
  CHECK(bye.front().samples_sent == static_cast<std::uint64_t>(kCount));
}

void echo_across_processes(Vendor mine, Vendor theirs, int domain, const std::string& name,
                           FastTransport t = FastTransport::udp) {
  auto p = make_participant(config_for(mine, domain, name, 4, t));
  EchoChild child(theirs, domain, p->config().partition, t);
  echo_exchange(*p, theirs, child);
}

}  // namespace

TEST_CASE("processes: an echo peer in another process answers bit for bit", "[bus][processes]") {
  SECTION("cyclone <-> cyclone") {
    if (skip_unless_built({Vendor::cyclone})) return;
    echo_across_processes(Vendor::cyclone, Vendor::cyclone, 180, "proc_cc");
  }
  SECTION("fast <-> fast") {
    if (skip_unless_built({Vendor::fast})) return;
    echo_across_processes(Vendor::fast, Vendor::fast, 181, "proc_ff");
  }
  SECTION("fast <-> cyclone") {
    if (skip_unless_built({Vendor::fast, Vendor::cyclone})) return;
    echo_across_processes(Vendor::fast, Vendor::cyclone, 182, "proc_fc");
  }
  SECTION("cyclone <-> fast") {
    if (skip_unless_built({Vendor::fast, Vendor::cyclone})) return;
    echo_across_processes(Vendor::cyclone, Vendor::fast, 183, "proc_cf");
  }
}

TEST_CASE("processes: Fast DDS over TCPv4 discovers, answers in order, and uses no UDP", "[bus][processes][tcp]") {
  if (skip_unless_built({Vendor::fast})) return;
  echo_across_processes(Vendor::fast, Vendor::fast, 185, "proc_ff_tcp", FastTransport::tcp);
}

// TCP connections go from the higher participant index to the lower. A participant that takes a lower
// index after its peer started (the index was held by a process that has since ended) is still found:
// the peer keeps reconnecting to the lower indices.
TEST_CASE("processes: over TCPv4 a participant at a lower index that appears later is found", "[bus][processes][tcp]") {
  if (skip_unless_built({Vendor::fast})) return;
  constexpr int kDomain = 186;
  const unsigned index0 = 7410 + 250 * kDomain, index1 = index0 + 2;  // listening ports of indices 0 and 1
  const std::string partition = "proc_ff_tcp_late_" + std::to_string(::getpid());
  // The placeholder takes index 0 and ends by itself after 3 s (no ErrorState comes: exit code 2).
  EchoChild placeholder(Vendor::fast, kDomain, partition + "_other", FastTransport::tcp, 3.0);
  REQUIRE(wait_listening(placeholder.pid(), index0, kDiscoveryTimeout));
  EchoChild child(Vendor::fast, kDomain, partition, FastTransport::tcp);
  REQUIRE(wait_listening(child.pid(), index1, kDiscoveryTimeout));
  REQUIRE(placeholder.exit_code(10s) == 2);
  BusConfig c = config_for(Vendor::fast, kDomain, "unused", 4, FastTransport::tcp);
  c.partition = partition;
  auto p = make_participant(c);
  REQUIRE(wait_listening(::getpid(), index0, kDiscoveryTimeout));  // this process now holds index 0
  echo_exchange(*p, Vendor::fast, child);
}
