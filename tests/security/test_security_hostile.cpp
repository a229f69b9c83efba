// Hostile participants against a secured run (docs/SECURITY.md), on each vendor (domains 133..134), each
// in its own process: none of them gets a sample in, and none of their samples is accepted by the plant,
// while a legitimate agent started at the same moment both receives and is received (the window of
// observation is tied to how long it took).
#include <catch2/catch.hpp>

#include <cstdio>
#include <memory>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "security_test_support.hpp"

using namespace swarmsim;
using namespace swarmsim::security::test;

namespace {

constexpr int kLegit = 1;    // p_e[0] (Command: f) marks who wrote a sample
constexpr int kControl = 2;
constexpr int kRogue = 10;   // + the rogue's index
constexpr auto kControlTimeout = 40s;

// One security-peer process (its own identity, as in a run). The vendor may refuse it at creation.
class Peer {
 public:
  Peer(const TempDir& root, std::string name, int marker, std::int32_t id, const bus::BusConfig& c, bool write = true)
      : name_(std::move(name)), marker_(marker), out_(root / ("peer-" + std::to_string(marker) + ".json")) {
    std::vector<std::string> argv{SWARMSIM_SECURITY_PEER, "--vendor", bus::to_string(c.vendor), "--domain",
                                  std::to_string(c.domain_id), "--partition", c.partition, "--marker",
                                  std::to_string(marker), "--id", std::to_string(id), "--timeout", "120",
                                  "--report", out_.string()};  // its counts apart from the vendor's logs
    if (c.security.enabled()) argv.insert(argv.end(), {"--secure", c.security.dir, "--identity", c.security.identity});
    if (!write) argv.push_back("--read-only");
    const std::string log = "peer-" + std::to_string(marker);
    process_ = std::make_unique<Process>(argv, Process::Options{root / (log + ".out"), root / (log + ".err"), {}});
  }
  // The last complete JSON line of its report (null before the first).
  nlohmann::json last() const {
    std::istringstream lines(read_file(out_));
    nlohmann::json j;
    for (std::string l; std::getline(lines, l);)
      if (!l.empty() && l.front() == '{' && l.back() == '}') j = nlohmann::json::parse(l, nullptr, false);
    return j.is_discarded() ? nlohmann::json() : j;
  }
  long in() const { const auto j = last(); return j.is_object() && j.contains("in") ? j["in"].get<long>() : 0; }
  long accepted(const char* topic, int marker) const {
    const auto j = last();
    const std::string k = std::to_string(marker);
    return j.is_object() && j.contains(topic) && j[topic].contains(k) ? j[topic][k].get<long>() : 0;
  }
  std::string refused() const { const auto j = last(); return j.is_object() && j.contains("refused") ? j["refused"].get<std::string>() : ""; }
  // SIGTERM, then its final counts (bounded).
  void stop() {
    process_->signal(SIGTERM);
    REQUIRE(process_->finish(20s) == 0);
  }
  const std::string& name() const { return name_; }
  int marker() const { return marker_; }
  bool may_read = false;  // holds credentials that let it read (agent 1's own)

 private:
  std::string name_;
  int marker_;
  fs::path out_;
  std::unique_ptr<Process> process_;
};

void hostile_run(bus::Vendor v, int domain) {
  TempDir root("sec-hostile");
  const fs::path good = root / "good", other = root / "other", forged = root / "forged", expired = root / "expired",
                 stolen = root / "stolen";
  make_security(good, 2);
  make_security(other, 2);  // another CA, the same names
  // Forged: agent-2's signed permissions edited to publish in every partition; the signature no longer matches.
  copy_dir(good, forged);
  write_file(forged / "agent-2.permissions.p7s",
             replace_once(read_file(good / "agent-2.permissions.p7s"), "swarmsim.*/agent-2</partition>",
                          "swarmsim.*/*</partition>"));
  // Expired: agent-2's permissions valid only in 2020, properly signed by the run's CA.
  copy_dir(good, expired);
  {
    std::string xml = read_file(good / "agent-2.permissions.xml");
    const auto a = xml.find("<validity>"), b = xml.find("</validity>");
    REQUIRE((a != std::string::npos && b != std::string::npos));
    xml.replace(a, b - a, "<validity><not_before>2020-01-01T00:00:00</not_before><not_after>2020-01-02T00:00:00</not_after>");
    write_file(expired / "agent-2.permissions.xml", xml);
    fs::remove(expired / "agent-2.permissions.p7s");
    sign(expired / "agent-2.permissions.xml", expired / "agent-2.permissions.p7s", good);
  }
  // Stolen: agent-1's certificate, key and permissions presented as agent-2 (its partition).
  copy_dir(good, stolen);
  for (const char* ext : {".pem", ".key", ".permissions.p7s"})
    fs::copy_file(good / (std::string("agent-1") + ext), stolen / (std::string("agent-2") + ext),
                  fs::copy_options::overwrite_existing);

  const std::string test = std::string("hostile_") + bus::to_string(v);
  auto cfg = [&](const fs::path& dir, const std::string& identity) { return secured(v, domain, test, dir, identity); };
  bus::BusConfig unsecured = cfg(good, "plant");
  unsecured.security = {};

  // The honest side: the plant reads error states and commands; agent 1 writes from the start.
  Peer plant(root, "plant", 0, 0, cfg(good, "plant"), false);
  Peer legit(root, "agent-1", kLegit, 1, cfg(good, "agent-1"));

  // At one moment: a legitimate agent 2 (the control) and the hostile ones, all writing as drone 2.
  const auto t0 = Clock::now();
  Peer control(root, "agent-2 (control)", kControl, 2, cfg(good, "agent-2"));
  std::vector<std::unique_ptr<Peer>> rogues;
  rogues.push_back(std::make_unique<Peer>(root, "no certificate", kRogue + 0, 2, unsecured));
  rogues.push_back(std::make_unique<Peer>(root, "another CA", kRogue + 1, 2, secured(v, domain, test, other, "agent-2")));
  rogues.push_back(std::make_unique<Peer>(root, "forged permissions", kRogue + 2, 2, cfg(forged, "agent-2")));
  rogues.push_back(std::make_unique<Peer>(root, "expired permissions", kRogue + 3, 2, cfg(expired, "agent-2")));
  rogues.push_back(std::make_unique<Peer>(root, "agent-1 in agent-2's partition", kRogue + 4, 2, cfg(stolen, "agent-2")));
  // Agent 1 itself writing as drone 2: its vendor lets it write (its own partition), the bus drops its samples.
  rogues.push_back(std::make_unique<Peer>(root, "agent-1 writing drone 2", kRogue + 5, 2, cfg(good, "agent-1")));
  rogues.back()->may_read = true;

  Clock::time_point control_done{};
  for (;;) {
    if (control.in() > 0 && plant.accepted("err", kControl) > 0 && plant.accepted("cmd", kControl) > 0) {
      control_done = Clock::now();
      break;
    }
    REQUIRE(Clock::now() - t0 < kControlTimeout);
    std::this_thread::sleep_for(20ms);
  }
  // Watch at least twice as long as the control needed to join, and at least 2 s more.
  const auto window_end = control_done + std::max<Clock::duration>(2s, 2 * (control_done - t0));
  while (Clock::now() < window_end) std::this_thread::sleep_for(50ms);
  for (auto& r : rogues) r->stop();
  control.stop();
  legit.stop();
  plant.stop();

  const double join_s = std::chrono::duration<double>(control_done - t0).count();
  std::printf("security hostile %s: control joined in %.3f s; plant accepted %ld error states of agent 1, %ld of the control\n",
              bus::to_string(v), join_s, plant.accepted("err", kLegit), plant.accepted("err", kControl));
  CHECK(plant.accepted("err", kLegit) > 0);
  CHECK(plant.accepted("cmd", kLegit) > 0);
  for (const auto& r : rogues) {
    const std::string why = r->refused();
    std::printf("security hostile %s: %-32s %s; samples in %ld, accepted error states %ld, commands %ld\n",
                bus::to_string(v), r->name().c_str(), why.empty() ? "created" : "refused by its own vendor", r->in(),
                plant.accepted("err", r->marker()), plant.accepted("cmd", r->marker()));
    INFO(r->name() << (why.empty() ? "" : " (refused: " + why + ")"));
    if (!r->may_read) CHECK(r->in() == 0);
    CHECK(plant.accepted("err", r->marker()) == 0);
    CHECK(plant.accepted("cmd", r->marker()) == 0);
  }
  // The one with stolen credentials must not get a writer into another agent's partition.
  CHECK_FALSE(rogues[4]->refused().empty());
}

}  // namespace
TEST_CASE("security: hostile participants get nothing in and nothing accepted (Fast DDS)", "[security][fast]") {
  if (skip_unless_ready({bus::Vendor::fast})) return;
  hostile_run(bus::Vendor::fast, 133);
}

TEST_CASE("security: hostile participants get nothing in and nothing accepted (Cyclone DDS)", "[security][cyclone]") {
  if (skip_unless_ready({bus::Vendor::cyclone})) return;
  hostile_run(bus::Vendor::cyclone, 134);
}
