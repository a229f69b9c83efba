// link_record.csv (docs/RESULTS.md): the rows of a scheduled outage derived from the link model's
// rules, and, for links with jitter, loss and reordering, the rows expanded tick by tick agree with
// the link's own counters in links.json (fresh, stale and no-data reads, lost, late) and cover every
// tick of every link exactly once.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "swarmsim/scenario/load.hpp"
#include "swarmsim/scenario/setup.hpp"
#include "swarmsim/sim/inproc.hpp"
#include "swarmsim/sim/link_record.hpp"

using namespace swarmsim;

namespace {

struct Row {
  long long from, to, k, ticks;
  double t;
  std::string read;
  double age_s;
  std::string seq;
  long long lost, late;
};

std::vector<Row> parse(const std::string& csv) {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  REQUIRE(line + "\n" == sim::link_record_csv_header());
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ls(line);
    for (std::string x; std::getline(ls, x, ',');) f.push_back(x);
    if (line.back() == ',') f.emplace_back();
    REQUIRE(f.size() == 10);
    rows.push_back({std::stoll(f[0]), std::stoll(f[1]), std::stoll(f[2]), std::stoll(f[3]), std::stod(f[4]), f[5],
                    std::stod(f[6]), f[7], std::stoll(f[8]), std::stoll(f[9])});
  }
  return rows;
}

Scenario crossing(double duration) {
  Scenario s = load_scenario_file(std::string(SWARMSIM_SOURCE_DIR) + "/scenarios/thesis/crossing-k5-0.5.yaml");
  s.duration_s = duration;
  return s;
}

// A links section whose default is the named preset (as a scenario file reads it).
netem::LinksSpec preset_links(const std::string& preset) {
  return load_scenario_string(R"(
name: x
duration: 1
formation: {rho_f: [0, 0, -1.5]}
drones:
  - {id: 1, reference: [-0.5, 0, 0], start: {position: [0.3, -0.01, 0]}}
  - {id: 2, reference: [0.5, 0, 0], start: {position: [-0.3, 0.01, 0]}}
links:
  default: )" + preset + "\n", "links.yaml").links;
}

}  // namespace

TEST_CASE("link record: a 2 s scheduled outage of link 1 -> 2 is one held row of 400 ticks, its samples lost", "[sim]") {
  // best_effort, no delay, stale hold (a link map without preset, docs/NETEM.md): every sample is read at
  // the tick it is sent, fresh and aged 0, except those sent in the outage [3 s, 5 s), which are lost;
  // over those 400 ticks the receiver holds the sample of tick 599, aged (k - 599) ticks.
  Scenario s = load_scenario_string(R"(
name: outage
duration: 6
formation: {rho_f: [0, 0, -1.5]}
drones:
  - {id: 1, reference: [-0.5, 0, 0], start: {position: [0.3, -0.01, 0]}}
  - {id: 2, reference: [0.5, 0, 0], start: {position: [-0.3, 0.01, 0]}}
links:
  default: ideal
  overrides:
    - {from: 1, to: 2, mode: best_effort, dropouts: [{at: 3, duration: 2}]}
)", "outage.yaml");
  sim::LinkRecorder record;
  const sim::RunOutput out = sim::run_inproc(s, {.trajectories = nullptr, .stop = nullptr, .link_record = &record, .on_frame = {}});
  record.finish();
  const std::vector<Row> rows = parse(record.text());
  REQUIRE(rows.size() == 4);
  // Rows in the order they end: 1 -> 2's first two at ticks 600 and 1000, where its reading changes;
  // then the rows open at the end, receivers in scenario order (drone 1 first): 2 -> 1, one fresh row.
  CHECK((rows[0].from == 1 && rows[0].to == 2 && rows[0].k == 0 && rows[0].ticks == 600 && rows[0].read == "fresh"));
  CHECK((rows[0].lost == 0 && rows[0].late == 0));
  CHECK((rows[1].from == 1 && rows[1].k == 600 && rows[1].ticks == 400 && rows[1].read == "held" && rows[1].seq == "599"));
  CHECK(rows[1].t == Approx(3.0).epsilon(1e-12));
  CHECK(rows[1].age_s == Approx(0.005).epsilon(1e-9));
  CHECK(rows[1].lost == 400);
  CHECK((rows[2].from == 2 && rows[2].to == 1 && rows[2].k == 0 && rows[2].ticks == 1200 && rows[2].read == "fresh"));
  CHECK(rows[2].age_s == 0.0);
  CHECK(rows[2].seq == "0");
  CHECK((rows[3].from == 1 && rows[3].k == 1000 && rows[3].ticks == 200 && rows[3].read == "fresh" && rows[3].seq == "1000"));
  CHECK(rows[3].age_s == 0.0);
  // links.json says the same: 400 lost, the longest outage 2 s.
  for (const auto& l : out.links.json())
    if (l["from"] == 1) {
      CHECK(l["lost"] == 400);
      CHECK(l["longest_outage_s"].get<double>() == Approx(2.0));
    }
}

TEST_CASE("link record: rows cover every tick once and agree with the link counters (jitter, loss, reordering)", "[sim]") {
  for (const char* preset : {"thesis-udp", "thesis-tcp", "thesis-tcp-backlog"}) {
    CAPTURE(preset);
    Scenario s = crossing(4.0);
    s.links = preset_links(preset);
    s.seed = 7;
    sim::LinkRecorder record;
    const sim::RunOutput out = sim::run_inproc(s, {.trajectories = nullptr, .stop = nullptr, .link_record = &record, .on_frame = {}});
    record.finish();
    const std::int64_t K = tick_count(s);
    struct Sum {
      long long fresh = 0, stale = 0, none = 0, lost = 0, late = 0, next_k = 0;
    };
    std::map<std::pair<long long, long long>, Sum> sums;
    const std::vector<Row> rows = parse(record.text());
    for (const Row& r : rows) {
      Sum& x = sums[{r.from, r.to}];
      REQUIRE(r.k == x.next_k);  // contiguous, in tick order, no overlap
      REQUIRE(r.ticks >= 1);
      CHECK(r.t == Approx(tick_time(s, r.k)).margin(1e-12));
      x.next_k += r.ticks;
      (r.read == "fresh" ? x.fresh : r.read == "none" ? x.none : x.stale) += r.ticks;
      x.lost += r.lost;
      x.late += r.late;
      if (r.read == "fresh" && r.seq != "") CHECK(r.age_s == Approx(r.k * tick_s(s) - std::stoll(r.seq) * tick_s(s)).margin(1e-9));
    }
    REQUIRE(sums.size() == out.links.json().size());
    for (const auto& l : out.links.json()) {
      const Sum& x = sums[{l["from"].get<long long>(), l["to"].get<long long>()}];
      CHECK(x.next_k == K);
      CHECK(x.fresh == l["reads"]["fresh"].get<long long>());
      CHECK(x.stale == l["reads"]["stale"].get<long long>());
      CHECK(x.none == l["reads"]["no_data"].get<long long>());
      CHECK(x.lost == l["lost"].get<long long>());
      CHECK(x.late == l["late"].get<long long>());
    }
    // Run-length coding pays: far fewer rows than ticks for the TCP-like links.
    if (std::string(preset) != "thesis-udp") CHECK(rows.size() < static_cast<std::size_t>(K) / 4);
  }
}

TEST_CASE("link record: off by default, and the run is the same with it on", "[sim]") {
  Scenario s = crossing(1.0);
  sim::TrajectorySink a, b;
  sim::LinkRecorder record;
  const sim::RunOutput off = sim::run_inproc(s, {.trajectories = &a, .stop = nullptr, .on_frame = {}});
  const sim::RunOutput on = sim::run_inproc(s, {.trajectories = &b, .stop = nullptr, .link_record = &record, .on_frame = {}});
  record.finish();
  CHECK(record.text().size() > std::string(sim::link_record_csv_header()).size());
  CHECK(a.text() == b.text());
  CHECK(off.links.json().dump() == on.links.json().dump());
}

TEST_CASE("link record: streamed to its file as the run goes, in bounded memory", "[sim]") {
  // Eight drones over thesis-udp (jitter beyond a tick: up to a row per link per tick), 56 links, 40 s:
  // up to 8000 x 56 rows of about 40 bytes (about 0.4 rows a tick a link come: 9.6 MB). The recorder
  // holds at most one 4 MiB piece plus a tick's rows; what it wrote is on disk before the run ends.
  Scenario s = load_scenario_file(std::string(SWARMSIM_SOURCE_DIR) + "/scenarios/thesis/swap8-kavoid.yaml");
  s.duration_s = 40.0;
  s.links = preset_links("thesis-udp");
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("swarmsim-lr-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / "link_record.csv";
  std::size_t most_held = 0;
  std::uintmax_t on_disk_before_end = 0;
  {
    sim::LinkRecorder record(file);
    sim::InprocOptions opt;
    opt.link_record = &record;
    opt.on_frame = [&](const sim::TickFrame&) {
      most_held = std::max(most_held, record.text().size());
      on_disk_before_end = std::filesystem::file_size(file);
    };
    const sim::RunOutput out = sim::run_inproc(s, opt);
    record.finish();
    const std::uintmax_t whole = std::filesystem::file_size(file);
    INFO("whole " << whole << " B, on disk before the end " << on_disk_before_end << " B, most held " << most_held << " B");
    REQUIRE(whole > (std::uintmax_t{6} << 20));  // past one piece: the test streams at least once
    CHECK(on_disk_before_end >= (std::uintmax_t{4} << 20));
    CHECK(most_held < (std::size_t{4} << 20) + 56 * 100);
    // The file is the whole record: every tick of every link once, as the in-memory recorder has it.
    std::ifstream in(file);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    sim::LinkRecorder memory;
    sim::InprocOptions again;
    again.link_record = &memory;
    sim::run_inproc(s, again);
    memory.finish();
    CHECK(text == memory.text());
    std::map<std::pair<long long, long long>, long long> next_k;
    for (const Row& r : parse(text)) {
      long long& k = next_k[{r.from, r.to}];
      REQUIRE(r.k == k);
      k += r.ticks;
    }
    CHECK(next_k.size() == 56);
    for (const auto& [link, k] : next_k) CHECK(k == tick_count(s));
  }
  std::filesystem::remove_all(dir);
}
