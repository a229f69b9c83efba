// `swarm sweep` and `swarm margin` as processes: exit codes, files, SIGINT keeps finished rows.
#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

const std::string kSwarm = std::string(SWARMSIM_BINARY_DIR) + "/orchestrator/swarm";
const std::string kCrossing = std::string(SWARMSIM_SOURCE_DIR) + "/scenarios/stress/crossing-tcp-k5-0.5.yaml";

struct Proc {
  int status = -1;
  std::string err, out;
};

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("swarmsim-sweep-cli-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// Starts `swarm ARGS...` with stdout/stderr in files; returns its pid.
pid_t start(const std::vector<std::string>& args, const fs::path& out, const fs::path& err) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::freopen(out.c_str(), "w", stdout);
    std::freopen(err.c_str(), "w", stderr);
    std::vector<char*> argv{const_cast<char*>(kSwarm.c_str())};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(kSwarm.c_str(), argv.data());
    ::_exit(127);
  }
  return pid;
}

Proc run(const std::vector<std::string>& args) {
  const fs::path tmp = fresh_dir("io");
  fs::create_directories(tmp);
  const pid_t pid = start(args, tmp / "out", tmp / "err");
  Proc p;
  ::waitpid(pid, &p.status, 0);
  p.out = slurp(tmp / "out");
  p.err = slurp(tmp / "err");
  fs::remove_all(tmp);
  return p;
}

int exit_code(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : -1; }

std::size_t lines(const std::string& s) { return std::size_t(std::count(s.begin(), s.end(), '\n')); }

}  // namespace

TEST_CASE("swarm sweep writes one row per run, a summary and refuses bad input", "[sweep]") {
  const fs::path dir = fresh_dir("ok");
  const Proc p = run({"sweep", kCrossing, "--grid", "delay=0,0.25", "--grid", "k_avoid=0.5", "--seeds", "3",
                      "--jobs", "2", "--out", dir.string()});
  INFO(p.err);
  REQUIRE(exit_code(p.status) == 0);
  CHECK_THAT(p.out, Contains("6 runs (2 grid points x 3 seeds), 0 failed"));
  CHECK(lines(slurp(dir / "sweep.csv")) == 1 + 6);
  CHECK(lines(slurp(dir / "summary.csv")) == 1 + 2);
  CHECK(fs::exists(dir / "scenario.yaml"));
  CHECK(fs::exists(dir / "sweep.json"));
  SECTION("an existing --out, an unknown key, a bad value: exit 3, one line naming it") {
    const Proc again = run({"sweep", kCrossing, "--out", dir.string()});
    CHECK(exit_code(again.status) == 3);
    CHECK_THAT(again.err, Contains("already exists"));
    const Proc key = run({"sweep", kCrossing, "--grid", "dleay=0.1", "--out", (dir / "x").string()});
    CHECK(exit_code(key.status) == 3);
    CHECK_THAT(key.err, Contains("swarm sweep: dleay: unknown sweep key"));
    CHECK(lines(key.err) == 1);
    const Proc val = run({"sweep", kCrossing, "--grid", "loss=0.5,1.5", "--out", (dir / "x").string()});
    CHECK(exit_code(val.status) == 3);
    CHECK_THAT(val.err, Contains("loss: value 1.5 is invalid"));
    CHECK_FALSE(fs::exists(dir / "x"));
  }
  fs::remove_all(dir);
}

TEST_CASE("a dds sweep gives the rows of the inproc sweep (lockstep equals inproc)", "[sweep][dds]") {
  const fs::path a = fresh_dir("dds-a"), b = fresh_dir("dds-b");
  const std::vector<std::string> grid{"--grid", "duration=1", "--grid", "k_avoid=0,0.5", "--seeds", "1", "--jobs", "1"};
  auto args = [&](const char* backend, const fs::path& out) {
    std::vector<std::string> v{"sweep", kCrossing, "--backend", backend, "--out", out.string()};
    v.insert(v.end(), grid.begin(), grid.end());
    return v;
  };
  const Proc in = run(args("inproc", a));
  const Proc dd = run(args("dds", b));
  INFO(dd.err);
  REQUIRE(exit_code(in.status) == 0);
  REQUIRE(exit_code(dd.status) == 0);
  // Every column but wall_time_s agrees.
  auto strip = [](const std::string& csv) {
    std::istringstream is(csv);
    std::string line, out, header;
    std::getline(is, header);
    std::vector<std::string> names;
    std::stringstream hs(header);
    for (std::string c; std::getline(hs, c, ',');) names.push_back(c);
    while (std::getline(is, line)) {
      std::stringstream ls(line);
      std::size_t i = 0;
      for (std::string c; std::getline(ls, c, ','); ++i)
        if (i < names.size() && names[i] != "wall_time_s") out += c + ",";
      out += "\n";
    }
    return out;
  };
  CHECK(strip(slurp(b / "sweep.csv")) == strip(slurp(a / "sweep.csv")));
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST_CASE("SIGINT stops a sweep: exit 130, finished rows kept whole, no child left", "[sweep]") {
  REQUIRE(::prctl(PR_SET_CHILD_SUBREAPER, 1) == 0);  // orphaned run processes would come to us
  const fs::path dir = fresh_dir("int");
  const fs::path tmp = fresh_dir("int-io");
  fs::create_directories(tmp);
  const pid_t pid = start({"sweep", kCrossing, "--grid", "delay=0,0.05,0.1,0.15,0.2,0.25,0.3,0.35,0.4,0.45",
                           "--seeds", "100", "--jobs", "2", "--out", dir.string()},
                          tmp / "out", tmp / "err");
  const auto t0 = std::chrono::steady_clock::now();
  while (lines(slurp(dir / "sweep.csv")) < 4 && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(20))
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ::kill(pid, SIGINT);
  int status = 0;
  ::waitpid(pid, &status, 0);
  INFO(slurp(tmp / "err"));
  CHECK(exit_code(status) == 130);
  const std::string csv = slurp(dir / "sweep.csv");
  CHECK(lines(csv) >= 4);
  CHECK(lines(csv) < 1 + 1000);
  CHECK(csv.back() == '\n');  // whole rows only
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  const auto columns = std::count(line.begin(), line.end(), ',');
  while (std::getline(in, line)) CHECK(std::count(line.begin(), line.end(), ',') == columns);
  CHECK_THAT(slurp(tmp / "err"), Contains("interrupted after"));
  // No wait needed: swarm reaps what it kills before it exits, so an orphan would already be ours (alive or a zombie).
  errno = 0;
  CHECK((::waitpid(-1, nullptr, WNOHANG) == -1 && errno == ECHILD));
  fs::remove_all(dir);
  fs::remove_all(tmp);
}

TEST_CASE("swarm margin prints per-seed brackets and the any-seed margin", "[sweep]") {
  const std::string ideal = std::string(SWARMSIM_SOURCE_DIR) + "/scenarios/thesis/crossing-k5-0.5.yaml";
  const Proc p = run({"margin", ideal, "--vary", "delay", "--lo", "0", "--hi", "0.4", "--tol", "0.01", "--jobs", "2"});
  INFO(p.err);
  REQUIRE(exit_code(p.status) == 0);
  CHECK_THAT(p.out, Contains("seed 1") && Contains("any seed: safe at delay = ") && Contains("(rounded down)"));
  const Proc bad = run({"margin", ideal, "--vary", "kp"});
  CHECK(exit_code(bad.status) == 3);
  CHECK_THAT(bad.err, Contains("give --lo and --hi"));
}

TEST_CASE("swarm sweep --keep collided with long grid keys: bounded names, every collided run kept, no leftovers",
          "[sweep]") {
  const fs::path dir = fresh_dir("keep-long");
  // Per-link keys set to the thesis-tcp values the links have already: 284 bytes of name.
  std::vector<std::string> args{"sweep", kCrossing, "--set", "duration=3", "--grid", "delay=0.3", "--out", dir.string(),
                                "--keep", "collided"};
  for (const char* link : {"1to2", "2to1"})
    for (const char* key : {"startup.loss=0.5", "random_dropouts.mean_duration=0.25", "quantisation.p_lsb=0.001", "rto=0.2"}) {
      args.push_back("--grid");
      args.push_back(std::string("links[") + link + "]." + key);
    }
  const Proc p = run(args);
  INFO(p.err);
  REQUIRE(exit_code(p.status) == 0);
  CHECK_THAT(p.out, Contains("1 runs kept"));
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir / "runs")) names.push_back(e.path().filename().string());
  REQUIRE(names.size() == 1);
  CHECK(names[0].size() <= 200);
  CHECK(names[0].rfind("p0-delay=0.3-links[1to2].startup.loss=0.5-", 0) == 0);
  CHECK_THAT(names[0], Contains("-h") && Contains("-seed1"));
  CHECK(fs::exists(dir / "runs" / names[0] / "metrics.json"));
  fs::remove_all(dir);
}

TEST_CASE("sweep and margin refuse more runs than they may hold, before any run", "[sweep]") {
  const fs::path dir = fresh_dir("huge");
  const Proc s = run({"sweep", kCrossing, "--seeds", "100000000", "--out", dir.string()});
  CHECK(exit_code(s.status) == 3);
  CHECK_THAT(s.err, Contains("100000000 runs") && Contains("1000000"));
  CHECK_FALSE(fs::exists(dir));
  const Proc m = run({"margin", kCrossing, "--vary", "delay", "--seeds", "100000000"});
  CHECK(exit_code(m.status) == 3);
  CHECK_THAT(m.err, Contains("--seeds") && Contains("1000000"));
}

TEST_CASE("swarm margin --vary send_every bisects whole numbers", "[sweep]") {
  const std::string ideal = std::string(SWARMSIM_SOURCE_DIR) + "/scenarios/thesis/crossing-k5-0.5.yaml";
  const Proc p = run({"margin", ideal, "--set", "duration=3", "--vary", "send_every", "--lo", "1", "--hi", "200",
                      "--probe", "1", "--jobs", "2"});
  INFO(p.out << p.err);
  REQUIRE(exit_code(p.status) == 0);
  std::smatch m;
  REQUIRE(std::regex_search(p.out, m, std::regex(R"(any seed: safe at send_every = (\d+), not at (\d+);)")));
  CHECK(std::stoi(m[2]) == std::stoi(m[1]) + 1);  // adjacent whole numbers
  const Proc frac = run({"margin", kCrossing, "--vary", "send_every", "--lo", "1.5", "--hi", "40"});
  CHECK(exit_code(frac.status) == 3);
  CHECK_THAT(frac.err, Contains("send_every takes whole numbers"));
}
