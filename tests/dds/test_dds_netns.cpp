// Separate hosts, simulated: two Linux network namespaces joined by a veth pair (10.231.0.1/30 and
// 10.231.0.2/30 inside the namespaces only; nothing leaves the machine). `swarm run --network
// system --attach` (the orchestrator and the swarm-plant it spawns) runs in namespace A, the
// swarm-agents it prints in namespace B (every interface, the vendors' multicast discovery); the
// run equals inproc byte for byte, and the agents' traffic demonstrably crossed the veth. Needs root and iproute2: otherwise SKIPPED (77), a failure with CI set.
// Domains 120..122.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <regex>
#include <string>

#include "dds_test_support.hpp"

using namespace swarmsim::dds::test;

namespace {

constexpr int kSkip = 77;  // SKIP_RETURN_CODE of this test in CTest

std::string find_ip() {
  for (const char* p : {"/usr/sbin/ip", "/sbin/ip", "/usr/bin/ip", "/bin/ip"})
    if (::access(p, X_OK) == 0) return p;
  return "";
}

struct Output {
  int rc;
  std::string out, err;
};

// Runs a short command to its end (bounded).
Output run_command(const std::vector<std::string>& argv) {
  TempDir d("cmd");
  Process p(argv, Process::Options{d / "out", d / "err", {}, false});
  const int rc = p.finish(20s);
  return {rc, read_file(d / "out"), read_file(d / "err")};
}

// Namespaces A and B of this process, joined by a veth pair; removed in the destructor.
class NetnsPair {
 public:
  explicit NetnsPair(std::string ip) : ip_(std::move(ip)) {
    const std::string tag = std::to_string(::getpid());
    a_ = "swdds" + tag + "a";
    b_ = "swdds" + tag + "b";
    const std::string va = "swv" + tag + "a", vb = "swv" + tag + "b";
    dev_a_ = va;
    try {
      setup(va, vb);
    } catch (...) {
      remove();
      throw;
    }
  }
  ~NetnsPair() { remove(); }
  NetnsPair(const NetnsPair&) = delete;
  NetnsPair& operator=(const NetnsPair&) = delete;

  std::vector<std::string> in_a(std::vector<std::string> argv) const { return in(a_, std::move(argv)); }
  std::vector<std::string> in_b(std::vector<std::string> argv) const { return in(b_, std::move(argv)); }
  // Packets namespace A's end of the veth received (from B).
  std::uint64_t rx_packets_a() const {
    const Output o = run_command({ip_, "-n", a_, "-j", "-s", "link", "show", dev_a_});
    return nlohmann::json::parse(o.out).at(0).at("stats64").at("rx").at("packets").get<std::uint64_t>();
  }

 private:
  void setup(const std::string& va, const std::string& vb) {
    step({"netns", "add", a_});
    step({"netns", "add", b_});
    step({"link", "add", va, "netns", a_, "type", "veth", "peer", "name", vb, "netns", b_});
    for (const auto& [ns, dev, addr] : {std::tuple{a_, va, "10.231.0.1/30"}, std::tuple{b_, vb, "10.231.0.2/30"}}) {
      step({"-n", ns, "addr", "add", addr, "dev", dev});
      step({"-n", ns, "link", "set", "lo", "up"});
      step({"-n", ns, "link", "set", dev, "up", "multicast", "on"});
      step({"-n", ns, "route", "add", "224.0.0.0/4", "dev", dev});  // multicast discovery goes out on the veth
    }
  }
  // Deleting a namespace also deletes its end of the veth, and with it the pair.
  void remove() {
    for (const auto& ns : {a_, b_}) run_command({ip_, "netns", "del", ns});
  }
  void step(std::vector<std::string> args) {
    args.insert(args.begin(), ip_);
    const Output o = run_command(args);
    if (o.rc != 0) {
      std::string cmd;
      for (const auto& a : args) cmd += a + " ";
      throw std::runtime_error(cmd + "failed (" + std::to_string(o.rc) + "): " + o.err);
    }
  }
  std::vector<std::string> in(const std::string& ns, std::vector<std::string> argv) const {
    argv.insert(argv.begin(), {ip_, "netns", "exec", ns});
    return argv;
  }
  std::string ip_, a_, b_, dev_a_;
};

// Namespaces a killed earlier run of this test left behind (its pid is gone).
void remove_stale(const std::string& ip) {
  const std::regex name("^swdds([0-9]+)[ab]\\b");
  std::istringstream in(run_command({ip, "netns", "list"}).out);
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (std::regex_search(line, m, name) && !exists(std::stoi(m[1])))
      run_command({ip, "netns", "del", line.substr(0, line.find(' '))});
  }
}

std::unique_ptr<NetnsPair> g_net;

void check_across_namespaces(const std::string& vendor, int domain) {
  TempDir dir("netns-" + vendor);
  const double duration_s = 3.0;
  const fs::path file = scenario_copy(dir, "crossing-k5-0.5", duration_s);
  REQUIRE(run_swarm(dir, "inproc", file, {"--quiet"}) == 0);
  const std::uint64_t rx0 = g_net->rx_packets_a();
  // The orchestrator (and the plant it spawns) in namespace A, on every interface.
  std::vector<std::string> argv{kSwarm, "run", file.string(), "--out", (dir / "results/dds").string(), "--network", "system",
                                "--attach"};
  for (const auto& a : dds_args(vendor, domain)) argv.push_back(a);
  fs::create_directories(dir / "tmp");
  Process run(g_net->in_a(argv), {dir / "run.out", dir / "run.err", {"TMPDIR=" + (dir / "tmp").string()}, false});
  REQUIRE(wait_for_text(dir / "run.err", "waiting for agent 2: ", run, 20s));
  const std::string printed = read_file(dir / "run.err");
  INFO(printed);
  // The agents in namespace B, started with the printed commands word for word.
  std::vector<std::unique_ptr<Process>> agents;
  for (int id : {1, 2}) {
    const auto cmd = printed_command(printed, id);
    REQUIRE(cmd.size() > 2);
    CHECK(std::find(cmd.begin(), cmd.end(), "system") != cmd.end());  // --network system
    agents.push_back(std::make_unique<Process>(
        g_net->in_b(cmd), Process::Options{"", dir / ("agent" + std::to_string(id) + ".err"), {}, false}));
  }
  const int rc = run.finish(kRunTimeout);
  const int rc1 = agents[0]->finish(20s), rc2 = agents[1]->finish(20s);
  const std::uint64_t rx = g_net->rx_packets_a() - rx0;
  INFO("vendor " << vendor << "\nswarm run " << rc << ": " << read_file(dir / "run.err") << "\nagent 1 " << rc1 << ": "
                 << read_file(dir / "agent1.err") << "\nagent 2 " << rc2 << ": " << read_file(dir / "agent2.err")
                 << "\nveth A rx packets " << rx);
  REQUIRE(rc == 0);
  CHECK(rc1 == 0);
  CHECK(rc2 == 0);
  CHECK(read_file(dir / "results/dds/trajectories.csv") == read_file(dir / "results/inproc/trajectories.csv"));
  CHECK(read_file(dir / "results/dds/links.json") == read_file(dir / "results/inproc/links.json"));
  // Every tick each agent sends its command to namespace A (no batching across ticks: the next
  // command waits for the next state): at least 2 agents x 600 ticks datagrams crossed the veth.
  CHECK(rx >= static_cast<std::uint64_t>(2 * duration_s * 200));
}

}  // namespace

TEST_CASE("swarm run --network system --attach in one namespace, its agents in another: cyclone", "[dds][netns]") {
  check_across_namespaces("cyclone", 120);
}

TEST_CASE("swarm run --network system --attach in one namespace, its agents in another: fast", "[dds][netns]") {
  check_across_namespaces("fast", 121);
}

TEST_CASE("swarm run --network system --attach in one namespace, its agents in another: mixed", "[dds][netns]") {
  check_across_namespaces("mixed", 122);
}

// What it needs is missing: SKIPPED (77) with the reason, or with CI set (not 0/false) a failure.
int missing(const std::string& why) {
  const char* ci = std::getenv("CI");
  const std::string v = ci ? ci : "";
  if (!v.empty() && v != "0" && v != "false" && v != "FALSE" && v != "False") {
    std::cout << "FAILED: under CI this test must run: " << why << "\n";
    return 1;
  }
  std::cout << "SKIPPED: " << why << "\n";
  return kSkip;
}

int main(int argc, char** argv) {
  if (::geteuid() != 0) return missing("network namespaces need root (euid " + std::to_string(::geteuid()) + ")");
  const std::string ip = find_ip();
  if (ip.empty()) return missing("iproute2's ip not found");
  remove_stale(ip);
  try {
    g_net = std::make_unique<NetnsPair>(ip);
  } catch (const std::exception& e) {
    g_net.reset();
    return missing(std::string("cannot set up the namespaces: ") + e.what());
  }
  const int rc = Catch::Session().run(argc, argv);
  g_net.reset();
  return rc;
}
