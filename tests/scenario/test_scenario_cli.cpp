// `swarm check`: exit 0 with one OK line per file, exit 2 with the ScenarioError on stderr.
#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace {

struct Run {
  int exit_code = -1;
  std::string out;
  std::string err;
};

const fs::path kWork = fs::path(SWARMSIM_BINARY_DIR) / "tests" / "scenario" / "cli_check_work";

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs the built `swarm` with `args` (already shell-quoted), capturing stdout and stderr.
Run swarm(const std::string& args) {
  fs::create_directories(kWork);
  const fs::path out = kWork / "stdout.txt", err = kWork / "stderr.txt";
  const std::string cmd = std::string("'") + SWARM_EXE + "' " + args + " >'" + out.string() + "' 2>'" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  REQUIRE(status != -1);
  REQUIRE(WIFEXITED(status));
  return Run{WEXITSTATUS(status), slurp(out), slurp(err)};
}

fs::path write(const std::string& name, const std::string& text) {
  fs::create_directories(kWork);
  const fs::path p = kWork / name;
  std::ofstream(p) << text;
  return p;
}

int count_lines(const std::string& s, const std::string& prefix) {
  int n = 0;
  std::istringstream in(s);
  for (std::string line; std::getline(in, line);) n += line.rfind(prefix, 0) == 0;
  return n;
}

}  // namespace

TEST_CASE("swarm check accepts every shipped scenario", "[scenario][cli]") {
  std::string args = "check";
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(fs::path(SWARMSIM_SOURCE_DIR) / "scenarios"))
    if (e.path().extension() == ".yaml") {
      args += " '" + e.path().string() + "'";
      ++files;
    }
  REQUIRE(files >= 7);
  const Run r = swarm(args);
  INFO(r.out << r.err);
  CHECK(r.exit_code == 0);
  CHECK(r.err.empty());
  CHECK(count_lines(r.out, "OK ") == files);
  const std::string crossing = (fs::path(SWARMSIM_SOURCE_DIR) / "scenarios/thesis/crossing-k5-0.5.yaml").string();
  CHECK(r.out.find("OK " + crossing + ": crossing-k5-0.5, 2 drones (2 flying), 26.49 s\n") != std::string::npos);
  const std::string virt = (fs::path(SWARMSIM_SOURCE_DIR) / "scenarios/thesis/virtual-k5-1.yaml").string();
  CHECK(r.out.find("OK " + virt + ": virtual-k5-1, 2 drones (1 flying), 22.73 s\n") != std::string::npos);
}

TEST_CASE("swarm check on a bad file exits 2 and names file, line and key on stderr", "[scenario][cli]") {
  const fs::path bad = write("bad.yaml",
                             "name: bad\n"
                             "duration: 5\n"
                             "drones:\n"
                             "  - id: 1\n"
                             "    reference: [1, 0, -1]\n"
                             "    start: {position: [0, 0, 0]}\n"
                             "    gains: {kp: -3}\n");
  const fs::path good = write("good.yaml",
                              "name: good\nduration: 5\ndrones:\n  - id: 1\n    reference: [1, 0, -1]\n"
                              "    start: {position: [0, 0, 0]}\n");
  const Run r = swarm("check '" + good.string() + "' '" + bad.string() + "'");
  INFO(r.out << r.err);
  CHECK(r.exit_code == 2);
  CHECK(r.err.find(bad.string() + ":7:") != std::string::npos);
  CHECK(r.err.find("drones[0].gains.kp: must be > 0") != std::string::npos);
  // The good file is still reported; nothing about the bad one on stdout.
  CHECK(r.out == "OK " + good.string() + ": good, 1 drones (1 flying), 5 s\n");

  const Run missing = swarm("check '" + (kWork / "absent.yaml").string() + "'");
  CHECK(missing.exit_code == 2);
  CHECK(missing.err.find("absent.yaml: <root>: cannot read scenario file") != std::string::npos);
}

TEST_CASE("swarm usage errors are CLI11's, with a non-zero exit", "[scenario][cli]") {
  CHECK(swarm("").exit_code != 0);                  // a subcommand is required
  CHECK(swarm("check").exit_code != 0);             // FILE is required
  CHECK(swarm("check --frobnicate x.yaml").exit_code != 0);
  CHECK(swarm("fly").exit_code != 0);
  const Run help = swarm("--help");
  CHECK(help.exit_code == 0);
  CHECK(help.out.find("check") != std::string::npos);
}

TEST_CASE("swarm run: a scenario file name with line breaks does not write YAML into the scenario as run",
          "[scenario][cli]") {
  const std::string name = "evil\ngusts: {force_sigma: 5, correlation_time: 1}\n#.yaml";
  const fs::path file = write(name,
                              "name: calm\nduration: 0.05\ndrones:\n  - id: 1\n    reference: [1, 0, -1]\n"
                              "    start: {position: [0, 0, 0]}\n");
  const fs::path out = kWork / "evil-run";
  fs::remove_all(out);
  const Run r = swarm("run '" + file.string() + "' --quiet --out '" + out.string() + "'");
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  const std::string as_run = slurp(out / "scenario.yaml");
  CHECK(as_run.find("\ngusts:") == std::string::npos);
  CHECK(as_run.find("\n# gusts: none\n") != std::string::npos);
  CHECK(as_run.find("evil\\ngusts: {force_sigma: 5, correlation_time: 1}\\n#.yaml\n") != std::string::npos);
  fs::remove_all(out);
  fs::remove(file);
}
