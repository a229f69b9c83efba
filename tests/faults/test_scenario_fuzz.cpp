// Scenario fuzzer: seeded mutations of every shipped scenario (duration cut to 0.05 s) through
// `swarm check` and, for what it accepts, `swarm run --backend inproc`, each a child process with
// a timeout. Accepted: exit 0, one "OK FILE: ..." line, and a run that exits 0 leaving a complete
// results directory. Rejected: exit 2, nothing on stdout, exactly one line on stderr of the form
// "FILE:LINE:COL: KEY: REASON". Anything else (a signal, another code, a timeout, an exception
// text without file and key, an accepted file whose run fails, half-written results) is a failure.
// SWARMSIM_FUZZ_CASES (default 150; CTest label faults-long runs 1000) and SWARMSIM_FUZZ_SEED.
#include <catch2/catch.hpp>

#include <sys/stat.h>

#include <algorithm>
#include <iostream>
#include <map>
#include <sstream>
#include <nlohmann/json.hpp>

#include "dds_test_support.hpp"
#include "scenario_mutator.hpp"

using namespace swarmsim::dds::test;
using swarmsim::faults::Pcg32;

namespace {

constexpr auto kCheckTimeout = 20s;  // a check takes milliseconds; the bound is for a loaded CI machine
constexpr auto kRunTimeout = 30s;    // a 0.05 s run takes < 0.2 s

std::uint64_t env_number(const char* name, std::uint64_t def) {
  const char* v = std::getenv(name);
  return v && *v ? std::stoull(v) : def;
}

std::vector<fs::path> base_files() {
  std::vector<fs::path> out;
  for (const char* sub : {"thesis", "stress"})
    for (const auto& e : fs::directory_iterator(fs::path(SWARMSIM_SOURCE_DIR) / "scenarios" / sub))
      if (e.path().extension() == ".yaml") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

// The drones of a flow-style list ("  - {id: ...}" a line each) cut to the first `keep`: the shipped
// 1000-agent swarm runs its 0.05 s in half a minute, most of it writing a million links.json entries.
std::string first_drones(const std::string& text, int keep) {
  std::istringstream in(text);
  std::string out, line;
  int seen = 0;
  while (std::getline(in, line))
    if (line.rfind("  - {id:", 0) != 0 || ++seen <= keep) out += line + "\n";
  return out;
}

struct Child {
  int code = -1;  // exit code, 128 + signal, -1 on timeout
  double wall_s = 0.0;
  std::string out, err;
};

Child run_child(const TempDir& dir, const std::vector<std::string>& argv, std::chrono::nanoseconds timeout) {
  const fs::path out = dir / "child.out", err = dir / "child.err";
  const auto t0 = Clock::now();
  Process p(argv, Process::Options{out, err, {}, false});
  Child c;
  c.code = p.finish(timeout);
  c.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  c.out = read_file(out);
  c.err = read_file(err);
  return c;
}

std::size_t line_count(const std::string& s) { return std::size_t(std::count(s.begin(), s.end(), '\n')); }

// "" if `err` is one line "FILE:LINE:COL: KEY: REASON" with LINE, COL >= 1 and a key; else why not.
std::string rejection_problem(const std::string& err, const std::string& file) {
  if (line_count(err) != 1 || err.back() != '\n') return "not exactly one line on stderr";
  const std::string head = file + ":";
  if (err.compare(0, head.size(), head) != 0) return "does not start with the file path";
  std::size_t at = head.size();
  for (int field = 0; field < 2; ++field) {
    const std::size_t digits = err.find_first_not_of("0123456789", at);
    if (digits == at || digits == std::string::npos || err[digits] != ':') return "no LINE:COL after the file";
    if (std::stol(err.substr(at, digits - at)) < 1) return "LINE or COL is 0";
    at = digits + 1;
  }
  if (err.compare(at, 1, " ") != 0) return "no ' KEY: ' after LINE:COL";
  const std::size_t key_end = err.find(": ", at + 1);
  if (key_end == std::string::npos || key_end == at + 1) return "no key path";
  if (key_end + 3 > err.size()) return "no reason after the key";
  return "";
}

// "" if `dir` holds exactly the files docs/RESULTS.md lists for --no-trajectories, all readable.
std::string results_problem(const fs::path& dir) {
  if (!fs::is_directory(dir)) return "no results directory";
  std::vector<std::string> names = dir_entries(dir);
  std::sort(names.begin(), names.end());
  if (names != std::vector<std::string>{"links.json", "metrics.json", "scenario.yaml"}) {
    std::string list;
    for (const auto& n : names) list += n + " ";
    return "results directory holds: " + list;
  }
  try {
    const auto m = nlohmann::json::parse(read_file(dir / "metrics.json"));
    if (m.at("schema") != "swarmsim.metrics/1" || m.at("ticks").get<long long>() < 1) return "metrics.json: no ticks";
    if (nlohmann::json::parse(read_file(dir / "links.json")).is_null()) return "links.json: null";
  } catch (const std::exception& e) {
    return std::string("results unreadable: ") + e.what();
  }
  if (read_file(dir / "scenario.yaml").find("name: ") == std::string::npos) return "scenario.yaml has no name";
  return "";
}

struct Tally {
  int accepted = 0, rejected = 0;
  std::map<std::string, int> failures;  // class -> count
  double check_max_s = 0.0, run_max_s = 0.0;
  std::string check_max_case, run_max_case;
  std::vector<std::string> examples;
  int failed() const {
    int n = 0;
    for (const auto& [k, v] : failures) n += v;
    return n;
  }
};

// Classifies one case file; keeps a failing one in the build tree for reproduction.
void run_case(const TempDir& dir, const fs::path& file, const std::string& label, Tally& t) {
  const auto fail = [&](const std::string& cls, const std::string& detail) {
    ++t.failures[cls];
    const fs::path keep = fs::path(SWARMSIM_BINARY_DIR) / "tests" / "faults" / "fuzz-failures";
    fs::create_directories(keep);
    fs::copy_file(file, keep / file.filename(), fs::copy_options::overwrite_existing);
    if (t.examples.size() < 12)
      t.examples.push_back(cls + ": " + file.filename().string() + " [" + label + "] " + detail.substr(0, 400));
  };
  const Child c = run_child(dir, {kSwarm, "check", file.string()}, kCheckTimeout);
  if (c.wall_s > t.check_max_s) t.check_max_s = c.wall_s, t.check_max_case = file.filename().string() + " [" + label + "]";
  if (c.code == -1) return fail("check hang", "");
  if (c.code >= 128) return fail("check crash", "signal " + std::to_string(c.code - 128) + ": " + c.err);
  if (c.code == 2) {
    if (!c.out.empty()) return fail("check rejection with stdout", c.out);
    if (const std::string why = rejection_problem(c.err, file.string()); !why.empty())
      return fail("check rejection unnamed", why + ": " + c.err);
    ++t.rejected;
    return;
  }
  if (c.code != 0) return fail("check exit " + std::to_string(c.code), c.err);
  if (c.out.rfind("OK " + file.string() + ": ", 0) != 0 || line_count(c.out) != 1 || !c.err.empty())
    return fail("check accepted without one OK line", c.out + c.err);

  const fs::path results = dir / "results", out = results / file.stem();
  const Child r = run_child(dir, {kSwarm, "run", "--backend", "inproc", file.string(), "--out", out.string(),
                                  "--no-trajectories", "--quiet"}, kRunTimeout);
  if (r.wall_s > t.run_max_s) t.run_max_s = r.wall_s, t.run_max_case = file.filename().string() + " [" + label + "]";
  if (r.code == -1) fail("run hang", "");
  else if (r.code >= 128) fail("run crash", "signal " + std::to_string(r.code - 128) + ": " + r.err);
  else if (r.code != 0) fail("run exit " + std::to_string(r.code) + " after check accepted", r.err);
  else if (!r.out.empty() || !r.err.empty()) fail("run --quiet printed", r.out + r.err);
  else if (const std::string why = results_problem(out); !why.empty()) fail("run results incomplete", why);
  else ++t.accepted;
  if (r.code != 0 && fs::exists(out)) fail("run failed but left results", out.string());
  std::error_code ec;
  if (fs::exists(results) && dir_entries(results).size() > (fs::exists(out) ? 1u : 0u))
    fail("run left a staging directory", "");
  fs::remove_all(results, ec);
}

}  // namespace

TEST_CASE("fuzzed scenarios: swarm check and swarm run never crash or hang, every rejection names file and key",
          "[faults][fuzz]") {
  const int cases = int(env_number("SWARMSIM_FUZZ_CASES", 150));
  const std::uint64_t seed = env_number("SWARMSIM_FUZZ_SEED", 20250501);
  const std::vector<fs::path> bases = base_files();
  REQUIRE(bases.size() >= 11);
  TempDir dir("fuzz cases");  // a space in every path: messages must quote it whole
  std::vector<std::string> texts;
  for (const fs::path& b : bases)
    texts.push_back(first_drones(replace_line(read_file(b), "duration:", "duration: 0.05  # [s] cut for the fuzzer"), 64));

  Tally base;
  for (std::size_t i = 0; i < bases.size(); ++i) {
    const fs::path f = dir / ("base-" + bases[i].filename().string());
    write_file(f, texts[i]);
    run_case(dir, f, "unmutated", base);
  }
  INFO("unmutated: " << (base.examples.empty() ? "" : base.examples.front()));
  REQUIRE(base.accepted == int(bases.size()));  // every shipped scenario, cut short, checks and runs

  Tally t;
  Pcg32 rng(seed);
  for (int k = 0; k < cases; ++k) {
    const std::size_t b = rng.below(std::uint32_t(bases.size()));
    std::string what;
    const std::string text = swarmsim::faults::mutate(texts[b], rng, what);
    const fs::path f = dir / ("case-" + std::to_string(k) + "-" + bases[b].filename().string());
    write_file(f, text);
    run_case(dir, f, what, t);
    fs::remove(f);
  }

  std::cout << "scenario fuzz: " << cases << " cases (seed " << seed << ", " << bases.size()
            << " shipped scenarios): " << t.accepted << " accepted and ran, " << t.rejected
            << " rejected with file:line:col and key, " << t.failed() << " failures";
  for (const auto& [cls, n] : t.failures) std::cout << "; " << cls << ": " << n;
  std::cout << "\nscenario fuzz: slowest check " << t.check_max_s << " s (" << t.check_max_case << "), slowest run "
            << t.run_max_s << " s (" << t.run_max_case << ")\n";
  for (const auto& e : t.examples) std::cout << "  " << e << "\n";
  CHECK(t.failed() == 0);
  CHECK(t.accepted + t.rejected + t.failed() >= cases);  // a case can fail twice (run failed and left results)
  CHECK(t.accepted > 0);  // the mutations reach `swarm run`, not only the parser
  CHECK(t.rejected > 0);
}

// File-level cases, every scenario file against every --out: devices, a FIFO with no writer, a
// directory, a file over the 8 MiB cap, empty and binary files, symlinks, a 250-byte name; --out with
// a trailing / or /., existing, a dangling symlink, under a file, too long a name, "..". The file is
// judged first (exit 2, one line naming it), then --out (exit 3, one line naming --out), else the run
// lands whole where --out says (exit 0). Never a hang, never a staging directory left.
TEST_CASE("fuzzed files and --out paths: devices, FIFOs, huge files, long names, odd --out", "[faults][fuzz]") {
  TempDir dir("fuzz files");
  const std::string good = replace_line(read_file(base_files().front()), "duration:", "duration: 0.05");
  const fs::path ok = dir / "ok.yaml";
  write_file(ok, good);
  const fs::path fifo = dir / "fifo.yaml";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  const fs::path huge = dir / "huge.yaml";
  write_file(huge, good + std::string(9u << 20, '#'));  // a comment past the cap: valid YAML, too big
  const fs::path empty = dir / "empty.yaml", binary = dir / "binary.yaml";
  write_file(empty, "");
  std::string noise(4096, '\0');
  Pcg32 rng(7);
  for (char& ch : noise) ch = static_cast<char>(rng.below(256));
  write_file(binary, noise);
  const fs::path link = dir / "link.yaml", dangling = dir / "dangling.yaml";
  fs::create_symlink(ok, link);
  fs::create_symlink(dir / "nowhere.yaml", dangling);
  const fs::path long_name = dir / (std::string(245, 'n') + ".yaml");
  write_file(long_name, good);
  fs::create_directories(dir / "a-dir.yaml");
  const struct {
    fs::path file;
    bool valid;
  } files[] = {{ok, true},       {link, true},      {long_name, true},     {"/dev/zero", false},
               {"/dev/null", false}, {fifo, false}, {dir / "a-dir.yaml", false}, {huge, false},
               {empty, false},   {binary, false},   {dangling, false}};

  const fs::path outs = dir / "outs";
  fs::create_directories(outs / "existing");
  write_file(outs / "a-file", "x");
  fs::create_symlink(outs / "gone", outs / "dangling");
  int n = 0, runs = 0;
  for (const auto& f : files) {
    const struct {
      std::string given;  // --out as typed
      std::string lands;  // where the results must be ("" : refused)
    } cases[] = {{(outs / ("r" + std::to_string(n) + "/")).string(), "r" + std::to_string(n)},
                 {(outs / ("s" + std::to_string(n) + "/.")).string(), "s" + std::to_string(n)},
                 {(outs / ("ü space " + std::to_string(n))).string(), "ü space " + std::to_string(n)},
                 {(outs / "existing").string(), ""},
                 {(outs / "dangling").string(), ""},
                 {(outs / "a-file" / "x").string(), ""},
                 {(outs / std::string(201, 'L')).string(), ""},
                 {(outs / "existing" / "..").string(), ""}};
    for (const auto& o : cases) {
      ++n;
      const Child c = run_child(dir, {kSwarm, "run", f.file.string(), "--quiet", "--out", o.given}, kCheckTimeout);
      INFO("file " << f.file.filename().string().substr(0, 40) << " --out " << o.given << "\nexit " << c.code
                   << "\nstderr: " << c.err);
      if (!f.valid) {
        CHECK(c.code == 2);
        CHECK(line_count(c.err) == 1);
        CHECK(c.err.find(f.file.string()) != std::string::npos);
      } else if (o.lands.empty()) {
        CHECK(c.code == 3);
        CHECK(line_count(c.err) == 1);
        CHECK(c.err.find("--out") != std::string::npos);
      } else {
        CHECK(c.code == 0);
        CHECK(c.err.empty());
        CHECK(fs::exists(outs / o.lands / "metrics.json"));
        CHECK(fs::exists(outs / o.lands / "trajectories.csv"));
        ++runs;
      }
      CHECK(c.wall_s < 15.0);  // refused at once, never blocked on a device or a FIFO
      for (const auto& e : fs::directory_iterator(outs))
        CHECK(e.path().filename().string().find(".partial-") == std::string::npos);
    }
  }
  CHECK(runs == 9);  // 3 valid files x 3 good --out
  CHECK(dir_entries(outs / "existing").empty());
  CHECK(read_file(outs / "a-file") == "x");
  std::cout << "file fuzz: " << n << " file x --out cases, " << runs << " ran, the rest refused as documented\n";
}
