// `swarm run --backend dds --vendor fast --fast-transport udp-shm` beyond parsing (docs/BUS.md: udp_shm
// "adds shared memory (Fast DDS <-> Fast DDS on this host)"; docs/DDS.md section 10: a transport changes
// transport only, a lockstep run stays byte-identical to inproc). The run completes, its processes do map
// Fast DDS shared-memory transport segments (/dev/shm/fastrtps_port*) while the default transport's
// (UDP only) never do, and trajectories.csv and links.json equal the default transport's and inproc's
// byte for byte. Domains 211..212.
#include <catch2/catch.hpp>

#include <algorithm>
#include <map>

#include <nlohmann/json.hpp>

#include "dds_test_support.hpp"

using namespace swarmsim::dds::test;

namespace {

// Runs `swarm` to its end; meanwhile polls the /proc/PID/maps of its children (plant and agents) and
// counts the children seen mapping a Fast DDS shared-memory transport port segment.
struct Observed {
  int rc = -1;
  int children_seen = 0, children_with_shm = 0;
};
Observed run_watching_shm(const TempDir& dir, const std::string& tag, const fs::path& scenario,
                          std::vector<std::string> extra, SwarmRun& r) {
  r = start_swarm(dir, tag, scenario, std::move(extra), dir / "tmp");
  std::map<pid_t, bool> seen;  // child -> maps a /dev/shm/fastrtps_port segment
  const auto deadline = Clock::now() + kRunTimeout;
  while (r.process->running() && Clock::now() < deadline) {
    for (pid_t c : children_of(r.process->pid())) {
      const std::string cmd = cmdline_of(c);
      if (cmd.find("swarm-plant") == std::string::npos && cmd.find("swarm-agent") == std::string::npos) continue;
      bool& shm = seen[c];
      if (!shm) shm = read_file("/proc/" + std::to_string(c) + "/maps").find("/dev/shm/fastrtps_port") != std::string::npos;
    }
    std::this_thread::sleep_for(20ms);
  }
  Observed o;
  o.rc = r.process->finish(5s);
  o.children_seen = static_cast<int>(seen.size());
  for (const auto& [pid, shm] : seen) o.children_with_shm += shm ? 1 : 0;
  return o;
}

}  // namespace

TEST_CASE("dds lockstep over Fast DDS udp-shm uses shared memory and equals udp and inproc byte for byte",
          "[dds][process][shm]") {
  TempDir dir("fast-shm");
  // 8 s of sim: 1600 ticks, about a second of wall time in lockstep, long enough to see the processes.
  const fs::path file = scenario_copy(dir, "crossing-k5-0.5", 8.0);
  REQUIRE(run_swarm(dir, "inproc", file, {"--quiet"}) == 0);
  const std::string ref = read_file(dir / "results/inproc/trajectories.csv");
  REQUIRE(std::count(ref.begin(), ref.end(), '\n') == 1 + 2 * 1600);  // header + a row per drone per tick

  SwarmRun shm, udp;
  auto shm_args = dds_args("fast", 211);
  shm_args.insert(shm_args.end(), {"--fast-transport", "udp-shm", "--quiet"});
  const Observed o_shm = run_watching_shm(dir, "udp-shm", file, shm_args, shm);
  INFO(read_file(shm.stderr_file));
  REQUIRE(o_shm.rc == 0);
  auto udp_args = dds_args("fast", 212);  // the default transport: no --fast-transport
  udp_args.push_back("--quiet");
  const Observed o_udp = run_watching_shm(dir, "udp", file, udp_args, udp);
  INFO(read_file(udp.stderr_file));
  REQUIRE(o_udp.rc == 0);

  // Shared memory really used: the plant and both agents were seen, and each mapped an SHM port segment;
  // over the default transport none did.
  CHECK(o_shm.children_seen == 3);
  CHECK(o_shm.children_with_shm == o_shm.children_seen);
  CHECK(o_udp.children_seen == 3);
  CHECK(o_udp.children_with_shm == 0);

  const std::string shm_csv = read_file(shm.out_dir / "trajectories.csv");
  CHECK(shm_csv == read_file(udp.out_dir / "trajectories.csv"));
  CHECK(shm_csv == ref);
  CHECK(read_file(shm.out_dir / "links.json") == read_file(udp.out_dir / "links.json"));
  CHECK(read_file(shm.out_dir / "links.json") == read_file(dir / "results/inproc/links.json"));
  const auto m_shm = nlohmann::json::parse(read_file(shm.out_dir / "metrics.json"));
  const auto m_udp = nlohmann::json::parse(read_file(udp.out_dir / "metrics.json"));
  CHECK(m_shm["vendor"] == "fast");
  CHECK(m_shm["fast_transport"] == "udp-shm");
  CHECK(m_udp["fast_transport"] == "udp");
  CHECK(m_shm["verdict"] == m_udp["verdict"]);
  CHECK(m_shm["ticks"] == 1600);
  for (const auto& p : m_shm["processes"]) CHECK(p["ok"] == true);
  CHECK(read_file(shm.stdout_file).empty());  // --quiet
}
