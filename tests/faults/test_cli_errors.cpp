// Every command line's errors: unknown flags, missing or bad values, missing files, unwritable
// output directories, a drone id not in the scenario. Each gives exactly one line on stderr that
// names the culprit, nothing on stdout, no output directory, and the exit code of
// core/exit_codes.hpp: 3 usage, 2 invalid scenario (a missing file included), 6 discovery timeout.
// Nodes are given domain 57 and a 2 s discovery timeout; none of these cases reaches discovery, except
// the lone nodes (domains 55 and 56), which must time out.
#include <catch2/catch.hpp>

#include <sys/stat.h>

#include <iostream>

#include "dds_test_support.hpp"

using namespace swarmsim::dds::test;

namespace {

constexpr int kInvalidScenario = 2;  // core/exit_codes.hpp
constexpr int kUsage = 3;
constexpr int kDiscoveryTimeout = 6;  // core/exit_codes.hpp

struct Case {
  std::string what;
  std::vector<std::string> argv;  // argv[0] is the program
  int code;
  std::string names;  // text the error line must contain
};

std::vector<std::string> node_args(const std::string& scenario, const std::string& domain = "57",
                                   const std::string& discovery_timeout = "2") {
  return {"--scenario", scenario, "--domain", domain, "--partition", "faults", "--run-id", "faults-cli",
          "--discovery-timeout", discovery_timeout};
}

std::vector<std::string> cat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

TEST_CASE("command-line errors: one line naming the culprit, the documented exit code, nothing written",
          "[faults][cli]") {
  TempDir dir("cli");
  const std::string F = thesis_scenario("crossing-k5-0.5");
  const std::string V = thesis_scenario("virtual-k5-0");  // drone 2 is virtual
  const std::string missing = (dir / "no-such.yaml").string();
  const std::string bad = (dir / "bad.yaml").string();
  const std::string crossing = read_file(F);
  write_file(bad, replace_line(crossing, "duration:", "duration: -1"));
  const std::string bad_at =  // "FILE:LINE:" of the duration line, counted in the text
      bad + ":" + std::to_string(1 + std::count(crossing.begin(), crossing.begin() + crossing.find("\nduration:") + 1, '\n')) + ":";
  const fs::path a_file = dir / "a-file";
  write_file(a_file, "x");
  const fs::path existing = dir / "existing";
  fs::create_directories(existing);
  const std::string out = (dir / "out").string();
  const std::string under_file = (a_file / "out").string();       // ENOTDIR
  const std::string under_proc = "/proc/swarmsim-faults-cli/out";  // not creatable, even for root
  const fs::path dangling = dir / "dangling";
  fs::create_symlink(dir / "nowhere", dangling);
  const std::string long_name = (dir / "long.yaml").string();
  write_file(long_name, replace_line(crossing, "name:", "name: " + std::string(129, 'n')));
  const std::string fifo = (dir / "fifo.yaml").string();
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  const std::string huge = (dir / "huge.yaml").string();
  write_file(huge, crossing + "# " + std::string(9u << 20, 'x') + "\n");
  const std::string many = (dir / "many.yaml").string();  // 113 virtual drones and one flying: 114 participants
  {
    std::string text = replace_line(crossing, "duration:", "duration: 1");
    text = text.substr(0, text.find("\ndrones:") + 1) + "drones:\n  - {id: 0, reference: [0, 0, 0], start: {position: [0, 0, 0]}}\n";
    for (int i = 1; i <= 112; ++i)
      text += "  - {id: " + std::to_string(i) + ", kind: virtual, reference: [" + std::to_string(i) + ", 0, 0]}\n";
    write_file(many, text);
  }
  const std::string full = (dir / "full.yaml").string();
  write_file(full, replace_line(crossing, "feedforward:", "feedforward: full"));

  const std::vector<Case> cases{
      {"no subcommand", {kSwarm}, kUsage, "subcommand"},
      {"unknown subcommand", {kSwarm, "fly"}, kUsage, "fly"},
      {"run: unknown flag", {kSwarm, "run", F, "--bogus", "--out", out}, kUsage, "--bogus"},
      {"run: no FILE", {kSwarm, "run", "--out", out}, kUsage, "file"},
      {"run: bad --backend", {kSwarm, "run", F, "--backend", "tcp", "--out", out}, kUsage, "--backend"},
      {"run: --domain 0", {kSwarm, "run", F, "--backend", "dds", "--domain", "0", "--out", out}, kUsage, "--domain"},
      {"run: --seed -1", {kSwarm, "run", F, "--seed", "-1", "--out", out}, kUsage, "--seed"},
      {"run: missing file", {kSwarm, "run", missing, "--out", out}, kInvalidScenario, missing},
      {"run: invalid file", {kSwarm, "run", bad, "--out", out}, kInvalidScenario, bad_at},
      {"run: --out exists", {kSwarm, "run", F, "--out", existing.string()}, kUsage, existing.string()},
      {"run: --out under a file", {kSwarm, "run", F, "--out", under_file}, kUsage, under_file},
      {"run: --out not creatable", {kSwarm, "run", F, "--out", under_proc}, kUsage, under_proc},
      {"run: --secure without dds", {kSwarm, "run", F, "--secure", existing.string(), "--out", out}, kUsage,
       "--secure"},
      {"run: --out a dangling symlink", {kSwarm, "run", F, "--out", dangling.string()}, kUsage, "symlink"},
      {"run: --out .", {kSwarm, "run", F, "--out", (dir / "existing" / ".").string()}, kUsage, "already exists"},
      {"run: --seed 2^64", {kSwarm, "run", F, "--seed", "18446744073709551616", "--out", out}, kUsage, "--seed"},
      {"run: --vendor without dds", {kSwarm, "run", F, "--vendor", "fast", "--out", out}, kUsage, "--vendor: needs --backend dds"},
      {"run: --attach without dds", {kSwarm, "run", F, "--attach", "--out", out}, kUsage, "--attach: needs --backend dds"},
      {"run: --time without dds", {kSwarm, "run", F, "--time", "realtime", "--out", out}, kUsage, "--time: needs --backend dds"},
      {"run: --discovery-timeout 1e10", {kSwarm, "run", F, "--backend", "dds", "--discovery-timeout", "1e10", "--out", out},
       kUsage, "--discovery-timeout"},
      {"run: --discovery-timeout nan", {kSwarm, "run", F, "--backend", "dds", "--discovery-timeout", "nan", "--out", out},
       kUsage, "--discovery-timeout"},
      {"run: feedforward full on dds", {kSwarm, "run", full, "--backend", "dds", "--out", out}, kUsage, "feedforward full"},
      {"run: a 129-character name", {kSwarm, "run", long_name, "--out", out}, kInvalidScenario, "at most 128 characters"},
      {"check: a 129-character name", {kSwarm, "check", long_name}, kInvalidScenario, "at most 128 characters"},
      {"sweep: --timeout 1e10", {kSwarm, "sweep", F, "--timeout", "1e10", "--out", out}, kUsage, "--timeout"},
      {"sweep: --timeout nan", {kSwarm, "sweep", F, "--timeout", "nan", "--out", out}, kUsage, "--timeout"},
      {"sweep: --jobs 0", {kSwarm, "sweep", F, "--jobs", "0", "--out", out}, kUsage, "not in range 1 to 1024"},
      {"margin: --timeout 1e10", {kSwarm, "margin", F, "--vary", "delay", "--timeout", "1e10"}, kUsage, "--timeout"},
      {"check: a device", {kSwarm, "check", "/dev/zero"}, kInvalidScenario, "not a regular file"},
      {"check --backend dds: 113 drones", {kSwarm, "check", "--backend", "dds", many}, kInvalidScenario, "at most 112"},
      {"run --backend dds: 113 drones", {kSwarm, "run", many, "--backend", "dds", "--out", out}, kUsage, "at most 112"},
      {"check: a FIFO", {kSwarm, "check", fifo}, kInvalidScenario, "not a regular file"},
      {"check: a 9 MiB file", {kSwarm, "check", huge}, kInvalidScenario, "at most 8 MiB"},
      {"check: unknown flag", {kSwarm, "check", "--bogus", F}, kUsage, "--bogus"},
      {"check: no FILE", {kSwarm, "check"}, kUsage, "FILE"},
      {"check: missing file", {kSwarm, "check", missing}, kInvalidScenario, missing},
      {"sweep: unknown flag", {kSwarm, "sweep", F, "--bogus", "--out", out}, kUsage, "--bogus"},
      {"sweep: missing file", {kSwarm, "sweep", missing, "--out", out}, kInvalidScenario, missing},
      {"sweep: --out under a file", {kSwarm, "sweep", F, "--grid", "k_avoid=0.5", "--out", under_file}, kUsage,
       under_file},
      {"sweep: --out not creatable", {kSwarm, "sweep", F, "--grid", "k_avoid=0.5", "--out", under_proc}, kUsage,
       under_proc},
      {"sweep: id not in the scenario", {kSwarm, "sweep", F, "--grid", "drones[99].kp=1", "--out", out}, kUsage, "99"},
      {"sweep: --seeds 0", {kSwarm, "sweep", F, "--seeds", "0", "--out", out}, kUsage, "--seeds"},
      {"margin: unknown flag", {kSwarm, "margin", F, "--vary", "delay", "--bogus"}, kUsage, "--bogus"},
      {"margin: no --vary", {kSwarm, "margin", F}, kUsage, "--vary"},
      {"margin: missing file", {kSwarm, "margin", missing, "--vary", "delay"}, kInvalidScenario, missing},
      {"margin: id not in the scenario", {kSwarm, "margin", F, "--vary", "drones[99].k_avoid", "--lo", "0", "--hi", "1"},
       kUsage, "99"},
      {"agent: id not in the scenario", cat({kAgent, "--id", "99"}, node_args(F)), kUsage, "99"},
      {"agent: id of a virtual drone", cat({kAgent, "--id", "2"}, node_args(V)), kUsage, "virtual"},
      {"agent: id not a number", cat({kAgent, "--id", "one"}, node_args(F)), kUsage, "--id"},
      {"agent: no --id", cat({kAgent}, node_args(F)), kUsage, "--id"},
      {"agent: unknown flag", cat({kAgent, "--id", "1", "--bogus"}, node_args(F)), kUsage, "--bogus"},
      {"agent: missing file", cat({kAgent, "--id", "1"}, node_args(missing)), kInvalidScenario, missing},
      {"agent: invalid file", cat({kAgent, "--id", "1"}, node_args(bad)), kInvalidScenario, bad_at},
      {"agent: --discovery-timeout 1e10", cat({kAgent, "--id", "1"}, node_args(F, "57", "1e10")), kUsage,
       "--discovery-timeout"},
      {"agent: --stats-dir not a directory", cat({kAgent, "--id", "1", "--stats-dir", a_file.string()}, node_args(F)),
       kUsage, a_file.string()},
      {"plant: unknown flag", cat({kPlant, "--bogus"}, node_args(F)), kUsage, "--bogus"},
      {"plant: --id is not its flag", cat({kPlant, "--id", "99"}, node_args(F)), kUsage, "--id"},
      {"plant: missing file", cat({kPlant}, node_args(missing)), kInvalidScenario, missing},
      {"plant: invalid file", cat({kPlant}, node_args(bad)), kInvalidScenario, bad_at},
      {"plant: --domain 231", cat({kPlant}, node_args(F, "231")), kUsage, "--domain"},
      {"plant: no --partition", {kPlant, "--scenario", F, "--domain", "57", "--run-id", "r"}, kUsage, "--partition"},
  };

  int passed = 0;
  for (const Case& c : cases) {
    const fs::path o = dir / "case.out", e = dir / "case.err";
    Process p(c.argv, Process::Options{o, e, {}, false});
    const int rc = p.finish(30s);
    const std::string err = read_file(e), stdout_text = read_file(o);
    INFO(c.what << "\nstderr: " << err << "stdout: " << stdout_text);
    const bool ok = rc == c.code && stdout_text.empty() && std::count(err.begin(), err.end(), '\n') == 1 &&
                    err.back() == '\n' && err.find(c.names) != std::string::npos && !fs::exists(out) &&
                    !fs::exists(under_proc) && dir_entries(existing).empty();
    CHECK(rc == c.code);
    CHECK(stdout_text.empty());
    CHECK(std::count(err.begin(), err.end(), '\n') == 1);
    CHECK(err.find(c.names) != std::string::npos);
    CHECK_FALSE(fs::exists(out));
    CHECK(dir_entries(existing).empty());
    passed += ok;
  }
  auto left = dir_entries(dir.path());
  std::sort(left.begin(), left.end());
  CHECK(left == std::vector<std::string>{"a-file", "bad.yaml", "case.err", "case.out", "dangling", "existing", "fifo.yaml",
                                         "full.yaml", "huge.yaml", "long.yaml", "many.yaml"});
  std::cout << "cli errors: " << passed << " of " << cases.size()
            << " bad command lines gave one line naming the culprit, the documented exit code, nothing written\n";
}

TEST_CASE("a node alone: its discovery times out with exit code 6 and one line saying what it missed",
          "[faults][cli]") {
  TempDir dir("lone");
  const std::string F = thesis_scenario("crossing-k5-0.5");
  const std::vector<Case> cases{
      {"plant alone (domain 55)", cat({kPlant}, node_args(F, "55", "1")), kDiscoveryTimeout,
       "swarm-plant: discovery timed out: SwarmState writer matched 0 of 2"},
      {"agent alone (domain 56)", cat({kAgent, "--id", "1"}, node_args(F, "56", "1")), kDiscoveryTimeout,
       "swarm-agent 1: discovery timed out: SwarmState reader matched 0 of 1"},
  };
  for (const Case& c : cases) {
    const fs::path o = dir / "case.out", e = dir / "case.err";
    Process p(c.argv, Process::Options{o, e, {}, false});
    const int rc = p.finish(30s);
    const std::string err = read_file(e);
    INFO(c.what << "\nstderr: " << err);
    CHECK(rc == c.code);
    CHECK(read_file(o).empty());
    CHECK(std::count(err.begin(), err.end(), '\n') == 1);
    CHECK(err.find(c.names) != std::string::npos);
  }
}

TEST_CASE("--out with a trailing separator or /. names the same directory, and the run lands there",
          "[faults][cli]") {
  TempDir dir("outslash");
  const std::string F = (dir / "short.yaml").string();
  write_file(F, replace_line(read_file(thesis_scenario("crossing-k5-0.5")), "duration:", "duration: 0.05"));
  for (const std::string given : {"ts/", "ts3/.", "ts4//"}) {
    const fs::path o = dir / "case.out", e = dir / "case.err";
    Process p({kSwarm, "run", F, "--quiet", "--out", (dir / given).string()}, Process::Options{o, e, {}, false});
    INFO(given << "\nstderr: " << read_file(e));
    CHECK(p.finish(30s) == 0);
    const std::string name = given.substr(0, given.find('/'));
    CHECK(fs::exists(dir / name / "metrics.json"));
    CHECK(fs::exists(dir / name / "trajectories.csv"));
  }
}

TEST_CASE("an agent that exits 0 before t = 0 ends the run at once, named, not after the discovery timeout",
          "[faults][cli]") {
  TempDir dir("early-exit");
  const fs::path bin = dir / "bin";
  fs::create_directories(bin);
  fs::create_symlink(kPlant, bin / "swarm-plant");
  write_file(bin / "swarm-agent", "#!/bin/sh\nexit 0\n");  // an agent that quits cleanly at once
  fs::permissions(bin / "swarm-agent", fs::perms::owner_all);
  const fs::path o = dir / "case.out", e = dir / "case.err";
  const auto t0 = std::chrono::steady_clock::now();
  Process p({kSwarm, "run", thesis_scenario("crossing-k5-0.5"), "--backend", "dds", "--domain", "54",
             "--discovery-timeout", "60", "--quiet", "--out", (dir / "out").string()},
            Process::Options{o, e, {"SWARMSIM_BIN_DIR=" + bin.string(), "TMPDIR=" + dir.path().string()}, false});
  const int rc = p.finish(90s);
  const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string err = read_file(e);
  INFO("stderr: " << err);
  CHECK(rc == 1);
  CHECK(err.find("exited with code 0") != std::string::npos);
  CHECK(waited < 30.0);  // the 60 s discovery timeout was not waited out
  CHECK_FALSE(fs::exists(dir / "out"));
}

TEST_CASE("the results root from the environment: a relative XDG_DATA_HOME is ignored, a bad root named by its variable",
          "[faults][cli]") {
  TempDir dir("xdg");
  const std::string F = (dir / "short.yaml").string();
  write_file(F, replace_line(read_file(thesis_scenario("crossing-k5-0.5")), "duration:", "duration: 0.05"));
  const fs::path a_file = dir / "a-file";
  write_file(a_file, "x");
  // The children get this process's environment (where a variable set twice is read at its first entry).
  const char* const home_was = ::getenv("HOME");
  const std::string home_before = home_was ? home_was : "";
  ::unsetenv("SWARMSIM_RESULTS");
  ::unsetenv("XDG_DATA_HOME");
  const fs::path o = dir / "case.out", e = dir / "case.err";
  {
    Process p({kSwarm, "run", F, "--quiet"}, Process::Options{o, e, {"SWARMSIM_RESULTS=" + (a_file / "r").string()}, false});
    CHECK(p.finish(30s) == kUsage);
    const std::string err = read_file(e);
    INFO(err);
    CHECK(err.rfind("swarm run: SWARMSIM_RESULTS: '" + (a_file / "r").string(), 0) == 0);
    CHECK(std::count(err.begin(), err.end(), '\n') == 1);
  }
  {
    // The XDG Base Directory spec: a relative path in XDG_DATA_HOME is invalid and is ignored, so HOME's default holds.
    const std::string relative = "swarmsim-relative-xdg-" + std::to_string(::getpid());
    const fs::path home = dir / "home";
    ::setenv("HOME", home.c_str(), 1);
    Process p({kSwarm, "run", F, "--quiet"}, Process::Options{o, e, {"XDG_DATA_HOME=" + relative}, false});
    const int rc = p.finish(30s);
    if (home_was) ::setenv("HOME", home_before.c_str(), 1);
    CHECK(rc == 0);
    INFO(read_file(e));
    const bool under_relative = fs::exists(relative);
    fs::remove_all(relative);
    CHECK_FALSE(under_relative);
    REQUIRE(fs::is_directory(home / ".local/share/swarmsim/results"));
    CHECK(dir_entries(home / ".local/share/swarmsim/results").size() == 1);
  }
}
