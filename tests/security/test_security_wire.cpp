// The payload is not readable on the wire (docs/SECURITY.md): while a secured agent sends a marker
// value to the plant, a raw capture of the loopback interface never contains the marker's 8 bytes;
// the same exchange unsecured does contain them (the capture sees payloads). Root only (AF_PACKET),
// else SKIPPED. Domains 135..138.
#include <catch2/catch.hpp>

#include <arpa/inet.h>
#include <linux/if_ether.h>
#include <linux/if_packet.h>
#include <net/if.h>
#include <sys/socket.h>
#include <sys/time.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "security_test_support.hpp"

using namespace swarmsim;
using namespace swarmsim::security::test;

namespace {

constexpr double kMarker = 123456789.0;  // p_e[0] and f of every sample the agent writes
constexpr long kSamples = 200;           // the plant must accept this many before the capture stops

// Every frame on `lo` while it runs (both directions), up to 64 MB.
class LoopbackCapture {
 public:
  // False (and errno's reason in why()) if the process may not open a raw socket.
  bool open() {
    fd_ = ::socket(AF_PACKET, SOCK_RAW, htons(ETH_P_ALL));
    if (fd_ < 0) {
      why_ = std::strerror(errno);
      return false;
    }
    sockaddr_ll a{};
    a.sll_family = AF_PACKET;
    a.sll_protocol = htons(ETH_P_ALL);
    a.sll_ifindex = static_cast<int>(::if_nametoindex("lo"));
    timeval tv{0, 100000};
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    if (a.sll_ifindex == 0 || ::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
      why_ = std::string("bind lo: ") + std::strerror(errno);
      return false;
    }
    thread_ = std::thread([this] {
      std::vector<char> buf(65536);
      while (!stop_.load()) {
        const ssize_t n = ::recv(fd_, buf.data(), buf.size(), 0);
        if (n > 0 && bytes_.size() < (64u << 20)) {
          bytes_.insert(bytes_.end(), buf.begin(), buf.begin() + n);
          ++frames_;
        }
      }
    });
    return true;
  }
  ~LoopbackCapture() {
    stop();
    if (fd_ >= 0) ::close(fd_);
  }
  void stop() {
    stop_.store(true);
    if (thread_.joinable()) thread_.join();
  }
  // Occurrences of `pattern` in everything captured (call after stop()).
  long count(const std::string& pattern) const {
    long n = 0;
    for (auto it = bytes_.begin(); (it = std::search(it, bytes_.end(), pattern.begin(), pattern.end())) != bytes_.end(); ++it) ++n;
    return n;
  }
  std::size_t bytes() const { return bytes_.size(); }
  long frames() const { return frames_; }
  const std::string& why() const { return why_; }

 private:
  int fd_ = -1;
  std::string why_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
  std::vector<char> bytes_;
  long frames_ = 0;
};

std::string marker_bytes() {
  std::string s(sizeof kMarker, '\0');
  std::memcpy(s.data(), &kMarker, sizeof kMarker);  // little-endian x86-64 = XCDR1 little-endian
  return s;
}

// The plant's count of accepted error states carrying the marker, from its last JSON line.
long plant_accepted(const fs::path& out) {
  std::istringstream lines(read_file(out));
  long n = 0;
  for (std::string l; std::getline(lines, l);) {
    if (l.empty() || l.front() != '{' || l.back() != '}') continue;
    const auto j = nlohmann::json::parse(l, nullptr, false);
    const std::string k = std::to_string(static_cast<int>(kMarker));
    if (j.is_object() && j.contains("err") && j["err"].contains(k)) n = j["err"][k].get<long>();
  }
  return n;
}

struct Capture {
  long occurrences, accepted, frames;
  std::size_t bytes;
};

// The agent (marker) and the plant (reader) in two processes, secured or not, under one capture.
Capture exchange(bus::Vendor v, int domain, const fs::path* secure, const TempDir& root) {
  LoopbackCapture cap;
  REQUIRE(cap.open());
  const std::string tag = std::string(bus::to_string(v)) + (secure ? "-secure" : "-plain");
  std::vector<std::string> common{"--vendor", bus::to_string(v), "--domain", std::to_string(domain), "--partition",
                                  "swarmsim.wire_" + std::to_string(::getpid()), "--timeout", "60"};
  auto argv = [&](const std::string& identity, const std::vector<std::string>& extra) {
    std::vector<std::string> a{SWARMSIM_SECURITY_PEER};
    a.insert(a.end(), common.begin(), common.end());
    if (secure) a.insert(a.end(), {"--secure", secure->string(), "--identity", identity});
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  const fs::path plant_out = root / (tag + "-plant.out");
  Process plant(argv("plant", {"--marker", "0", "--id", "0", "--read-only"}), {plant_out, {}, {}});
  Process agent(argv("agent-1", {"--marker", std::to_string(kMarker), "--id", "1"}), {{}, {}, {}});
  const auto deadline = std::chrono::steady_clock::now() + 40s;
  while (plant_accepted(plant_out) < kSamples && std::chrono::steady_clock::now() < deadline && plant.running())
    std::this_thread::sleep_for(20ms);
  agent.signal(SIGTERM);
  plant.signal(SIGTERM);
  CHECK(agent.finish(20s) == 0);
  CHECK(plant.finish(20s) == 0);
  cap.stop();
  return {cap.count(marker_bytes()), plant_accepted(plant_out), cap.frames(), cap.bytes()};
}

void check_wire(bus::Vendor v, int first_domain) {
  if (skip_unless_ready({v})) return;
  {
    LoopbackCapture probe;
    // Root is no build option: without it the case reports SKIPPED, in CI too.
    if (!probe.open() && swarmsim::test::skip("needs root for a raw capture of lo (" + probe.why() + ")")) return;
  }
  TempDir root("sec-wire");
  const fs::path sec = root / "sec";
  make_security(sec, 1);
  const Capture secured = exchange(v, first_domain, &sec, root);
  const Capture plain = exchange(v, first_domain + 1, nullptr, root);
  std::printf("security wire %s: secured: %ld samples accepted, %ld frames (%zu bytes) captured, marker seen %ld times; "
              "unsecured: %ld samples, marker seen %ld times\n",
              bus::to_string(v), secured.accepted, secured.frames, secured.bytes, secured.occurrences, plain.accepted,
              plain.occurrences);
  REQUIRE(secured.accepted >= kSamples);
  REQUIRE(plain.accepted >= kSamples);
  CHECK(plain.occurrences >= kSamples);  // the capture sees every unsecured sample's payload
  CHECK(secured.occurrences == 0);
}

}  // namespace

TEST_CASE("security: the payload is not readable on the wire (Fast DDS)", "[security][root][fast]") { check_wire(bus::Vendor::fast, 135); }

TEST_CASE("security: the payload is not readable on the wire (Cyclone DDS)", "[security][root][cyclone]") {
  check_wire(bus::Vendor::cyclone, 137);
}
