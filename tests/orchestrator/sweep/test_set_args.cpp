// --set KEY=VALUE (sweep keys and file paths), the per-link sweep keys, margins rounded to the tolerance.
#include <catch2/catch.hpp>

#include "sweep_fixtures.hpp"
#include "swarmsim/sim/inproc.hpp"
#include "swarmsim/sweep/grid.hpp"
#include "swarmsim/sweep/keys.hpp"
#include "swarmsim/sweep/margin_report.hpp"
#include "swarmsim/sweep/set_args.hpp"

using namespace swarmsim;
using namespace swarmsim::sweep;
using Catch::Matchers::Contains;

namespace {

const std::string kCrossing = std::string(SWARMSIM_SOURCE_DIR) + "/scenarios/thesis/crossing-k5-0.5.yaml";

std::string set_error(const std::vector<std::string>& sets) {
  try {
    load_with_sets(kCrossing, sets);
  } catch (const SweepError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("a per-link key sets one directed link, made from the default link", "[sweep]") {
  Scenario s = sweep_test::short_tcp_crossing(1.0);
  s.links.overrides.erase({2, 1});
  const netem::LinkConfig before_12 = s.links.overrides.at({1, 2});
  apply_key(s, "links[2to1].delay", 0.4);
  REQUIRE(s.links.overrides.count({2, 1}) == 1);
  netem::LinkConfig expected = s.links.default_link;  // a copy of the default with the one field changed
  expected.delay_s = 0.4;
  CHECK(s.links.overrides.at({2, 1}) == expected);
  CHECK(s.links.overrides.at({1, 2}) == before_12);  // the other direction untouched
  CHECK(s.links.default_link.delay_s != 0.4);
  apply_key(s, "links[1to2].loss", 0.25);
  CHECK(s.links.overrides.at({1, 2}).loss == 0.25);
  CHECK(s.links.overrides.at({1, 2}).delay_s == before_12.delay_s);
  CHECK_THROWS_WITH(apply_key(s, "links[1to7].delay", 0.1), Contains("no drone with id 7"));
  CHECK_THROWS_WITH(apply_key(s, "links[1to1].delay", 0.1), Contains("two different drones"));
  CHECK_THROWS_WITH(apply_key(s, "links[1to2].speed", 0.1), Contains("unknown link key 'speed'"));
  CHECK(is_sweep_key("links[1to2].delay"));
  CHECK(is_sweep_key("drones[3].k_avoid"));
  CHECK_FALSE(is_sweep_key("drones[0].gains.k_avoid"));  // a path in the file
  CHECK_FALSE(is_sweep_key("seed"));
}

TEST_CASE("a per-link key applies after the global ones, whatever the order given", "[sweep]") {
  for (const bool link_first : {true, false}) {
    Scenario s = sweep_test::thesis("crossing-k5-0.5");
    std::vector<std::pair<std::string, double>> keys{{"links[1to2].delay", 0.3}, {"delay", 0.1}};
    if (!link_first) std::swap(keys[0], keys[1]);
    apply_keys(s, keys);
    CHECK(s.links.default_link.delay_s == 0.1);
    CHECK(s.links.overrides.at({1, 2}).delay_s == 0.3);
  }
}

TEST_CASE("a per-link sweep varies that link only: its receiver's data arrives later", "[sweep]") {
  // Drone 2 reads drone 1 through link 1 -> 2 only; a delay on it leaves drone 1's view of 2 exact.
  const Scenario base = sweep_test::thesis("crossing-k5-0.5");
  const SweepPlan plan = make_plan(base, {parse_axis("links[1to2].delay=0,0.2")}, 1);
  REQUIRE(plan.runs.size() == 2);
  CHECK(plan.runs[0].scenario.links.overrides.at({1, 2}).delay_s == 0.0);
  CHECK(plan.runs[1].scenario.links.overrides.at({1, 2}).delay_s == 0.2);
  CHECK(plan.runs[1].scenario.links.overrides.count({2, 1}) == 0);
  CHECK(plan.runs[1].scenario.links.default_link.delay_s == 0.0);
  Scenario run = plan.runs[1].scenario;
  run.duration_s = 1.0;
  const auto links = sim::run_inproc(run, sim::InprocOptions{}).links.json();
  int seen = 0;
  for (const auto& l : links) {
    const double lo = l["latency_s"]["min"].get<double>(), hi = l["latency_s"]["max"].get<double>();
    if (l["from"] == 1 && l["to"] == 2) {  // the constant delay
      CHECK(lo == Approx(0.2));
      CHECK(hi == Approx(0.2));
      ++seen;
    }
    if (l["from"] == 2 && l["to"] == 1) {  // ideal
      CHECK(lo == 0.0);
      CHECK(hi == 0.0);
      ++seen;
    }
  }
  CHECK(seen == 2);
}

TEST_CASE("--set takes sweep keys and any path of the file; a bad one is named", "[sweep]") {
  const Scenario s = load_with_sets(kCrossing, {"duration=2.5", "k_avoid=0.25", "seed=9", "links.default=thesis-udp",
                                                "links[1to2].loss=0.5"});
  CHECK(s.duration_s == 2.5);
  for (const DroneSpec& d : s.drones) CHECK(d.gains.k_avoid == 0.25);
  CHECK(s.seed == 9);
  CHECK(s.links.default_link.preset == "thesis-udp");
  CHECK(s.links.overrides.at({1, 2}).loss == 0.5);
  CHECK(s.links.overrides.at({1, 2}).mode == s.links.default_link.mode);  // made from the set default
  CHECK(load_with_sets(kCrossing, {}).duration_s == 26.49);

  CHECK_THAT(set_error({"duration"}), Contains("--set: expected KEY=VALUE"));
  CHECK_THAT(set_error({"durashun=5"}), Contains("--set durashun=5: durashun: unknown key"));
  CHECK_THAT(set_error({"duration=abc"}), Contains("--set duration=abc: 'abc' is not a finite number"));
  CHECK_THAT(set_error({"duration=-1"}), Contains("--set duration=-1: duration"));
  CHECK_THAT(set_error({"delay=-0.1"}), Contains("--set delay=-0.1"));
  CHECK_THAT(set_error({"drones[7].k_avoid=1"}), Contains("no drone with id 7"));
  CHECK_THAT(set_error({"seed=1", "seed=2"}), Contains("seed given twice"));
  CHECK_THAT(set_error({"feedforward=sometimes"}), Contains("--set feedforward=sometimes: feedforward"));
  CHECK_THROWS_AS(load_with_sets(std::string(SWARMSIM_SOURCE_DIR) + "/no-such.yaml", {"seed=1"}), ScenarioError);
}

TEST_CASE("--set reaches every path under drones[I], not only the sweep gains", "[sweep]") {
  const std::string virt = std::string(SWARMSIM_SOURCE_DIR) + "/scenarios/thesis/virtual-k5-1.yaml";
  const Scenario s = load_with_sets(virt, {"drones[1].kind=flying", "drones[1].start={position: [2, 0, 0]}",
                                           "drones[0].reference=[1, 0.5, -1.5]", "drones[0].id=7",
                                           "drones[0].gains={kp: 2}", "drones[0].path={circle: {centre: [0, 0, 0], radius: 0.1, rate: 1, phase: 0}}"});
  CHECK(s.drones[1].kind == DroneKind::flying);
  CHECK(s.drones[1].initial.rho_W == Vec3(2, 0, 0));
  CHECK(s.drones[0].p_r_F == Vec3(1, 0.5, -1.5));
  CHECK(s.drones[0].id == 7);
  CHECK(s.drones[0].gains.kp == 2.0);
  CHECK(s.drones[0].gains.k_avoid == 0.0);  // the whole map set: the defaults' k5 = 0, not the file's 1
  CHECK(s.drones[0].path.active());
  CHECK(is_sweep_key("drones[1].k_avoid"));  // drone id 1's gain: still the sweep key
  CHECK_FALSE(is_sweep_key("drones[0].kind"));
  CHECK_FALSE(is_sweep_key("drones[0].gains"));
}

TEST_CASE("a bad --set is echoed on one line, a long value cut with its length", "[sweep]") {
  const std::string e = set_error({"name=a\nb: c\n" + std::string(100000, 'x')});
  CHECK(e.find('\n') == std::string::npos);
  CHECK_THAT(e, Contains("--set name=a\\nb: c\\nxxx"));
  CHECK_THAT(e, Contains("(100007 bytes)"));
  CHECK(e.size() < 2000);
  const std::string k = set_error({std::string(100000, 'k') + "=1"});
  CHECK(k.find('\n') == std::string::npos);
  CHECK(k.size() < 2000);
  CHECK_THAT(set_error({"duration=" + std::string(5000, '9') + "x"}), Contains("(5001 bytes)' is not a finite number"));
}

TEST_CASE("margins are rounded to the place of the tolerance's leading digit", "[sweep]") {
  CHECK(tol_decimals(0.005) == 3);
  CHECK(tol_decimals(0.01) == 2);
  CHECK(tol_decimals(0.25) == 1);
  CHECK(tol_decimals(1.0) == 0);
  CHECK(tol_decimals(40.0) == 0);
  CHECK(rounded_text(0.11953124999999999, 3) == "0.12");
  CHECK(rounded_text(0.1150390625, 3) == "0.115");
  CHECK(rounded_text(std::numeric_limits<double>::quiet_NaN(), 3).empty());

  MarginReport r;
  r.scenario = "x";
  r.options.key = "delay";
  r.options.tol = 0.005;
  r.axes = {parse_axis("k_avoid=0.2,0.5")};
  MarginResult a;
  a.kind = MarginKind::found;
  a.safe = 0.1150390625;
  a.collides = 0.11953124999999999;
  MarginResult b;
  b.kind = MarginKind::above_hi;
  b.safe = 1.0;
  r.points = {{{0.2}, a}, {{0.5}, b}};
  CHECK(margin_csv(r) ==
        "k_avoid,key,kind,safe,collides,tol,lo,hi,seeds,runs,non_monotone\n"
        "0.2,delay,found,0.115,0.12,0.005,0,1,1,0,0\n"
        "0.5,delay,above_hi,1,,0.005,0,1,1,0,0\n");
  const auto j = margin_json(r);
  CHECK(j["points"][0]["collides"] == 0.12);
  CHECK(j["points"][1]["collides"].is_null());
  const std::string svg = margin_svg(r);
  CHECK_THAT(svg, Contains("<svg"));
  CHECK(std::count(svg.begin(), svg.end(), '\n') > 10);
  CHECK_THAT(svg, Contains("class=\"margin\""));   // the found point
  CHECK_THAT(svg, Contains("class=\"beyond\""));   // the one beyond hi
}
