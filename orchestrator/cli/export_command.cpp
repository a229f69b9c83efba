// `swarm export RUN_DIR --mcap FILE`: the run as an MCAP file for Foxglove (docs/VIEW.md), written by
// scripts/mcap/export.js with the official MCAP writer (npm's @mcap/core) and Foxglove's published
// schemas (@foxglove/schemas), fetched by npm at build time into build/npm (scripts/npm-install.sh).
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "view/run_data.hpp"

#ifndef SWARMSIM_MCAP_SCRIPT
#error "SWARMSIM_MCAP_SCRIPT and SWARMSIM_NODE_MODULES are set by orchestrator/CMakeLists.txt"
#endif

namespace swarmsim::cli {

namespace {

namespace fs = std::filesystem;

struct ExportArgs {
  std::string dir, mcap;
};

std::string env_or(const char* name, const char* fallback) {
  const char* v = std::getenv(name);
  return v && *v ? v : fallback;
}

// Runs argv with NODE_PATH set; its exit status (127 if it could not start).
int run_node(const std::vector<std::string>& argv, const std::string& node_path) {
  const pid_t pid = ::fork();
  if (pid < 0) return 127;
  if (pid == 0) {
    ::setenv("NODE_PATH", node_path.c_str(), 1);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execvp(args[0], args.data());
    ::_exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

int export_mcap(const ExportArgs& a) {
  const std::string modules = env_or("SWARMSIM_NODE_MODULES", SWARMSIM_NODE_MODULES);
  const std::string script = env_or("SWARMSIM_MCAP_SCRIPT", SWARMSIM_MCAP_SCRIPT);
  const std::string node = env_or("SWARMSIM_NODE", "node");
  if (!fs::exists(fs::path(modules) / "@mcap" / "core") || !fs::exists(fs::path(modules) / "@foxglove" / "schemas")) {
    std::cerr << "swarm export: --mcap needs npm's @mcap/core and @foxglove/schemas in " << modules
              << " (scripts/npm-install.sh BUILD_DIR/npm fetches them; the build runs it when npm is installed)\n";
    return kExitFailed;
  }
  if (fs::exists(a.mcap)) {
    std::cerr << "swarm export: --mcap: '" << a.mcap << "' already exists\n";
    return kExitUsage;
  }
  nlohmann::json data;
  try {
    data = read_run_data(a.dir, 1, true);
  } catch (const RunDataError& e) {
    std::cerr << "swarm export: " << e.what() << "\n";
    return kExitInvalidScenario;
  }
  std::string tmp = (fs::temp_directory_path() / "swarm-export-XXXXXX").string();
  const int fd = ::mkstemp(tmp.data());
  if (fd < 0) {
    std::cerr << "swarm export: cannot create a temporary file in " << fs::temp_directory_path().string() << "\n";
    return kExitFailed;
  }
  ::close(fd);
  {
    std::ofstream o(tmp, std::ios::binary | std::ios::trunc);
    o << data.dump();
  }
  const int rc = run_node({node, script, tmp, a.mcap}, modules);
  std::error_code ec;
  fs::remove(tmp, ec);
  if (rc != 0) {
    std::cerr << "swarm export: " << node << " " << script << " ended with " << rc
              << (rc == 127 ? " (is Node.js installed? scripts/install-deps.sh)" : "") << "\n";
    return kExitFailed;
  }
  std::cout << a.mcap << "\n";
  return 0;
}

}  // namespace

void add_export_command(CLI::App& app) {
  auto a = std::make_shared<ExportArgs>();
  CLI::App* cmd = app.add_subcommand("export", "Write a run as an MCAP file for Foxglove (a 3D scene, per-drone series)");
  cmd->add_option("RUN_DIR", a->dir, "A results directory written by swarm run")->required();
  cmd->add_option("--mcap", a->mcap, "The MCAP file to write (must not exist)")->required();
  cmd->callback([a] {
    const int rc = export_mcap(*a);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace swarmsim::cli
