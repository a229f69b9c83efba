// Two processes on the bus (real RTPS over UDPv4 on loopback, no intra-process shortcut): this process
// talks to a swarmsim-bus-peer echo child, for every vendor pair (domains 180..183).
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <thread>

#include "bus_scenarios.hpp"

extern char** environ;

using namespace swarmsim::bus;
using namespace swarmsim::bus::test;

namespace {

// Spawns the echo peer; reaps it (SIGTERM after a bounded wait) when destroyed.
class EchoChild {
 public:
  EchoChild(Vendor v, int domain, const std::string& partition) {
    std::vector<std::string> args{SWARMSIM_BUS_PEER, "echo", "--vendor", to_string(v), "--domain",
                                  std::to_string(domain), "--partition", partition, "--timeout", "20"};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (posix_spawn(&pid_, SWARMSIM_BUS_PEER, nullptr, nullptr, argv.data(), environ) != 0) pid_ = -1;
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

void echo_across_processes(Vendor mine, Vendor theirs, int domain, const std::string& name) {
  const BusConfig c = config_for(mine, domain, name);
  auto p = make_participant(c);
  auto out = p->writer<ErrorStateMsg>();
  auto in = p->reader<CommandMsg>();
  auto status = p->reader<StatusMsg>();
  EchoChild child(theirs, domain, c.partition);
  REQUIRE(child.pid() > 0);

  // "Who is here": the child's transient-local Status names its pid, vendor and participant GUID.
  std::vector<StatusMsg> hello;
  REQUIRE(wait_for_ids(*status, {1}, hello, kDiscoveryTimeout).empty());
  CHECK(hello.front().pid == child.pid());
  CHECK(hello.front().vendor == theirs);
  CHECK(hello.front().state == ProcessState::ready);
  CHECK(hello.front().participant_guid.size() == 32);
  CHECK(hello.front().participant_guid != p->guid());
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

  REQUIRE(out->write(ErrorStateMsg{.id = 1, .seq = -1}));
  CHECK(child.exit_code(kDeliveryTimeout) == 0);
  std::vector<StatusMsg> bye;
  collect(*status, 1).swap(bye);
  REQUIRE(bye.size() == 1);
  CHECK(bye.front().state == ProcessState::done);
  CHECK(bye.front().samples_received == static_cast<std::uint64_t>(kCount + 1));
  CHECK(bye.front().samples_sent == static_cast<std::uint64_t>(kCount));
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
