// Results appear whole or not at all.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "swarmsim/sim/results_dir.hpp"

namespace fs = std::filesystem;
using swarmsim::sim::ResultsDir;

namespace {
fs::path scratch(const std::string& name) {
  fs::path p = fs::temp_directory_path() / ("swarmsim-test-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}
std::size_t entries(const fs::path& p) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(p), fs::directory_iterator{}));
}
}  // namespace

TEST_CASE("an uncommitted results directory leaves nothing behind", "[sim]") {
  const fs::path root = scratch("abort");
  {
    ResultsDir rd(root / "run");
    rd.write("metrics.json", "{}");
    CHECK_FALSE(fs::exists(root / "run"));
  }
  CHECK(entries(root) == 0);
  fs::remove_all(root);
}

TEST_CASE("a committed results directory has every file and no staging left", "[sim]") {
  const fs::path root = scratch("commit");
  {
    ResultsDir rd(root / "run");
    rd.write("a.txt", "alpha");
    rd.write("b.txt", "beta");
    rd.commit();
  }
  CHECK(entries(root) == 1);
  std::ifstream a(root / "run" / "a.txt");
  std::string s;
  a >> s;
  CHECK(s == "alpha");
  CHECK(fs::exists(root / "run" / "b.txt"));
  fs::remove_all(root);
}

TEST_CASE("results are never written over an existing directory", "[sim]") {
  const fs::path root = scratch("exists");
  fs::create_directories(root / "run");
  CHECK_THROWS_WITH(ResultsDir(root / "run"), Catch::Contains("already exists"));
  fs::remove_all(root);
}
