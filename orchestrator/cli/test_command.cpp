// `swarm test FILE... [--backend B] [--junit FILE]`: runs every scenario, checks its `expect:` section
// (docs/SCENARIO.md), prints a pass/fail table and optionally writes a JUnit XML report.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "out_dir.hpp"
#include "scenario_arg.hpp"
#include "stop_signal.hpp"
#include "swarmsim/dds/launcher.hpp"
#include "swarmsim/sim/expect_check.hpp"
#include "swarmsim/sim/inproc.hpp"
#include "swarmsim/sim/results.hpp"
#include "swarmsim/sim/results_dir.hpp"

namespace swarmsim::cli {

namespace {

struct TestArgs {
  std::vector<std::string> files;
  std::vector<std::string> sets;
  std::string backend = "inproc";
  std::string vendor = "cyclone";
  int domain = -1;
  std::string junit;
  std::string out;
};

enum class Outcome { pass, fail, skipped, error };

struct Case {
  std::string file, name;
  Outcome outcome = Outcome::error;
  std::string message;  // why it failed, was skipped or is an error
  std::vector<sim::ExpectCheck> checks;
  double time_s = 0.0;
};

std::string xml_escape(const std::string& t) {
  std::string o;
  for (const char ch : t) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '&') o += "&amp;";
    else if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '"') o += "&quot;";
    else if (c == '\'') o += "&apos;";
    else if (c < 0x20 && c != '\n' && c != '\t') o += "?";  // not allowed in XML 1.0
    else o += ch;
  }
  return o;
}

std::string seconds(double s) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", s);
  return b;
}

std::string check_line(const sim::ExpectCheck& c) {
  return c.name + ": expected " + c.expected + ", got " + c.actual;
}

// JUnit XML as Jenkins, GitLab and junitparser read it: one <testsuite>, one <testcase> per file.
std::string junit_xml(const std::vector<Case>& cases, const std::string& backend, double total_s) {
  const auto count = [&](Outcome o) { return std::count_if(cases.begin(), cases.end(), [o](const Case& c) { return c.outcome == o; }); };
  char stamp[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%S", std::gmtime(&now));
  std::ostringstream x;
  const std::string totals = "tests=\"" + std::to_string(cases.size()) + "\" failures=\"" + std::to_string(count(Outcome::fail)) +
                             "\" errors=\"" + std::to_string(count(Outcome::error)) + "\" skipped=\"" +
                             std::to_string(count(Outcome::skipped)) + "\" time=\"" + seconds(total_s) + "\"";
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x << "<testsuites name=\"swarm test\" " << totals << ">\n";
  x << "  <testsuite name=\"swarm test " << xml_escape(backend) << "\" " << totals << " timestamp=\"" << stamp << "\">\n";
  for (const Case& c : cases) {
    std::string cls = "swarm." + backend;
    const std::string dir = std::filesystem::path(c.file).parent_path().string();
    for (const char ch : dir) cls += ch == '/' ? '.' : ch;
    x << "    <testcase classname=\"" << xml_escape(cls) << "\" name=\"" << xml_escape(c.name) << "\" file=\""
      << xml_escape(c.file) << "\" time=\"" << seconds(c.time_s) << "\">\n";
    std::string detail;
    for (const sim::ExpectCheck& k : c.checks) detail += std::string(k.ok ? "ok     " : "FAILED ") + check_line(k) + "\n";
    switch (c.outcome) {
      case Outcome::pass: break;
      case Outcome::fail:
        x << "      <failure type=\"expectation\" message=\"" << xml_escape(c.message) << "\">" << xml_escape(detail) << "</failure>\n";
        break;
      case Outcome::skipped: x << "      <skipped message=\"" << xml_escape(c.message) << "\"/>\n"; break;
      case Outcome::error:
        x << "      <error type=\"run\" message=\"" << xml_escape(c.message) << "\">" << xml_escape(c.message) << "</error>\n";
        break;
    }
    if (!detail.empty()) x << "      <system-out>" << xml_escape(detail) << "</system-out>\n";
    x << "    </testcase>\n";
  }
  x << "  </testsuite>\n</testsuites>\n";
  return x.str();
}

// One scenario: load, run, check. `dir` (may be empty): where its results directory goes.
Case run_case(const TestArgs& a, const std::string& file, const std::filesystem::path& dir, const std::atomic<bool>& stop) {
  Case c;
  c.file = file;
  c.name = std::filesystem::path(file).stem().string();
  const auto t0 = std::chrono::steady_clock::now();
  const auto done = [&] {
    c.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return c;
  };
  Scenario s;
  try {
    s = sweep::load_with_sets(file, a.sets);
  } catch (const std::exception& e) {
    c.message = e.what();
    return done();
  }
  c.name = s.name;
  if (s.expect.empty()) {
    c.outcome = Outcome::skipped;
    c.message = "no expect: section";
    return done();
  }
  try {
    if (a.backend == "dds") dds::validate_dds_scenario(s);
    std::optional<sim::ResultsDir> rd;
    std::optional<sim::TrajectorySink> traj;
    if (!dir.empty()) {
      rd.emplace(dir);
      traj.emplace(rd->staged("trajectories.csv"));
    }
    sim::RunOutput out;
    if (a.backend == "dds") {
      dds::LaunchOptions o;
      o.run_id = sim::make_run_id(s.name, "dds");
      o.vendor = a.vendor;
      o.domain_id = a.domain;
      o.trajectories = traj ? &*traj : nullptr;
      out = dds::run_dds(s, o, stop);
    } else {
      sim::InprocOptions o;
      o.trajectories = traj ? &*traj : nullptr;
      o.stop = &stop;
      out = sim::run_inproc(s, o);
    }
    out.metrics["results_dir"] = dir.string();
    c.checks = sim::check_expectations(s.expect, out.metrics, out.links);
    out.metrics["expect"] = sim::expect_json(c.checks);
    if (rd) sim::write_results(*rd, s, out, traj ? &*traj : nullptr);
  } catch (const sim::Interrupted&) {
    throw;
  } catch (const std::exception& e) {
    c.message = std::string("the run failed: ") + e.what();
    return done();
  }
  std::size_t failed = 0;
  for (const sim::ExpectCheck& k : c.checks)
    if (!k.ok) c.message += (failed++ ? "; " : "") + check_line(k);
  c.outcome = failed ? Outcome::fail : Outcome::pass;
  if (failed) c.message = std::to_string(failed) + " of " + std::to_string(c.checks.size()) + " expectations failed: " + c.message;
  return done();
}

int test_command(const TestArgs& a) {
  std::filesystem::path out;
  if (!a.out.empty()) {
    out = normal_out_dir(a.out);
    if (const std::string why = out_dir_problem(out); !why.empty()) {
      std::cerr << "swarm test: --out: '" << out.string() << "' " << why << "\n";
      return kExitUsage;
    }
  }
  if (a.backend == "dds") {
    dds::LaunchOptions o;
    o.vendor = a.vendor;
    try {
      dds::validate_launch(o);
    } catch (const std::invalid_argument& e) {
      std::cerr << "swarm test: " << e.what() << "\n";
      return kExitUsage;
    }
  }
  for (const std::string& set : a.sets) {
    try {
      sweep::parse_set(set);
    } catch (const std::exception& e) {
      std::cerr << "swarm test: " << e.what() << "\n";
      return kExitUsage;
    }
  }
  const std::atomic<bool>& stop = install_stop_signal();
  std::vector<Case> cases;
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t width = 8;
  for (const std::string& f : a.files) width = std::max(width, std::filesystem::path(f).stem().string().size());
  const char* label[] = {"PASS ", "FAIL ", "SKIP ", "ERROR"};
  try {
    for (std::size_t i = 0; i < a.files.size(); ++i) {
      const std::filesystem::path dir =
          out.empty() ? std::filesystem::path() : out / (std::to_string(i) + "-" + std::filesystem::path(a.files[i]).stem().string());
      cases.push_back(run_case(a, a.files[i], dir, stop));
      const Case& c = cases.back();
      std::size_t ok = 0;
      for (const auto& k : c.checks) ok += k.ok;
      std::cout << label[int(c.outcome)] << "  " << std::setw(int(width)) << std::left << c.name << "  " << std::setw(7)
                << (c.checks.empty() ? "" : std::to_string(ok) + "/" + std::to_string(c.checks.size())) << "  "
                << std::setw(8) << std::right << seconds(c.time_s) + " s" << "  " << c.file << "\n";
      if (c.outcome == Outcome::fail)
        for (const auto& k : c.checks)
          if (!k.ok) std::cout << "       " << check_line(k) << "\n";
      if (c.outcome == Outcome::error || c.outcome == Outcome::skipped) std::cout << "       " << c.message << "\n";
      std::cout << std::flush;
    }
  } catch (const sim::Interrupted&) {
    std::cerr << "swarm test: interrupted; no report written\n";
    return kExitInterrupted;
  }
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto count = [&](Outcome o) { return std::count_if(cases.begin(), cases.end(), [o](const Case& c) { return c.outcome == o; }); };
  std::cout << cases.size() << " scenarios: " << count(Outcome::pass) << " passed, " << count(Outcome::fail) << " failed, "
            << count(Outcome::skipped) << " skipped, " << count(Outcome::error) << " errors\n";
  if (!out.empty()) std::cout << "results: " << out.string() << "\n";
  if (!a.junit.empty()) {
    const std::string tmp = a.junit + ".partial";
    std::ofstream f(tmp, std::ios::trunc);
    f << junit_xml(cases, a.backend, total);
    f.close();
    std::error_code ec;
    if (!f || (std::filesystem::rename(tmp, a.junit, ec), ec)) {
      std::filesystem::remove(tmp, ec);
      std::cerr << "swarm test: --junit: cannot write '" << a.junit << "'\n";
      return kExitFailed;
    }
  }
  return count(Outcome::fail) + count(Outcome::error) > 0 ? kExitFailed : 0;
}

}  // namespace

void add_test_command(CLI::App& app) {
  auto a = std::make_shared<TestArgs>();
  CLI::App* cmd = app.add_subcommand("test", "Run scenarios and check their expect: sections (a pass/fail table, JUnit XML)");
  cmd->add_option("FILE", a->files, "Scenario files (YAML) with an expect: section (docs/SCENARIO.md)")->required();
  add_set_option(cmd, a->sets);
  cmd->add_option("--backend", a->backend, "inproc, or dds (each a lockstep dds run)")->check(CLI::IsMember({"inproc", "dds"}));
  cmd->add_option("--vendor", a->vendor, "dds: fast | cyclone | mixed")->check(CLI::IsMember({"fast", "cyclone", "mixed"}));
  cmd->add_option("--domain", a->domain, "dds: DDS domain id (default 200 + pid % 30)")->check(CLI::Range(1, 230));
  cmd->add_option("--junit", a->junit, "Also write a JUnit XML report to this file (one testcase per scenario)");
  cmd->add_option("--out", a->out, "Also write every run's results directory into this new directory (default: none)");
  cmd->callback([a]() {
    const int rc = test_command(*a);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace swarmsim::cli
