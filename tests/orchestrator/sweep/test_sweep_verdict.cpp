// sweep.csv and summary.csv read the verdict: the three broken runs of tests/support/broken_runs.hpp
// (non-finite, flipped, agent lost) and a clean one as the four seeds of one grid point.
#include <catch2/catch.hpp>

#include <map>
#include <sstream>

#include "broken_runs.hpp"
#include "swarmsim/sweep/sweep.hpp"

using namespace swarmsim;
using namespace swarmsim::sweep;
using swarmsim::test::Broken;

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

// Row `line` of a CSV with `header` as {column: cell}.
std::map<std::string, std::string> row_of(const std::string& header, const std::string& line) {
  const auto h = split(header), c = split(line);
  REQUIRE(h.size() == c.size());
  std::map<std::string, std::string> m;
  for (std::size_t i = 0; i < h.size(); ++i) m[h[i]] = c[i];
  return m;
}

std::string strip(std::string s) {
  while (!s.empty() && s.back() == '\n') s.pop_back();
  return s;
}

RunResult result_of(const nlohmann::json& metrics) {
  RunResult r = result_from_metrics(metrics);
  r.ok = true;
  return r;
}

}  // namespace

TEST_CASE("sweep.csv and summary.csv: status, whole, counts and safe from the verdict", "[sweep][verdict]") {
  const Scenario clean = load_scenario_string(  // two drones taking off 1 m apart
      "name: clean\nduration: 2\ndrones:\n  - {id: 1, reference: [0, 0, -1], start: {position: [0, 0, 0]}}\n"
      "  - {id: 2, reference: [1, 0, -1], start: {position: [1, 0, 0]}}\n",
      "clean");
  const SweepPlan plan = make_plan(clean, {}, 4);
  Results results(4);
  results[0] = result_of(test::broken_metrics(Broken::non_finite));
  results[1] = result_of(test::broken_metrics(Broken::flipped));
  results[2] = result_of(test::broken_metrics(Broken::agent_lost));
  results[3] = result_of(sim::run_inproc(clean).metrics);
  const std::string header = strip(csv_header(plan));
  auto row = [&](std::size_t i) { return row_of(header, strip(csv_row(plan, i, *results[i]))); };

  const auto nf = row(0), fl = row(1), lost = row(2), ok = row(3);
  CHECK(nf.at("status") == "unphysical");
  CHECK(nf.at("whole") == "1");
  CHECK(std::stoi(nf.at("left_physics")) >= 2);
  CHECK(nf.at("safe") == "0");
  CHECK(fl.at("status") == "unphysical");
  CHECK(std::stoi(fl.at("left_physics")) > 0);
  CHECK(fl.at("safe") == "0");
  CHECK(lost.at("status") == "incomplete");
  CHECK(lost.at("whole") == "0");
  CHECK(lost.at("ticks_recorded") == "6000");
  CHECK(lost.at("safe") == "0");
  CHECK(lost.at("left_physics") == "1");  // its ground strike: the plant's policy turned the motors off
  CHECK(ok.at("status") == "ok");
  CHECK(ok.at("safe") == "1");

  std::istringstream in(summary_csv(plan, results));
  std::string sh, point;
  std::getline(in, sh);
  std::getline(in, point);
  const auto s = row_of(sh, point);
  CHECK(s.at("runs") == "4");
  CHECK(s.at("failed") == "0");
  CHECK(s.at("unphysical") == "3");  // and the lost agent's drone, motors off, struck the ground
  CHECK(s.at("incomplete") == "1");
  CHECK(s.at("safe") == "1");  // only the clean run: the agent-lost one is not whole
}

TEST_CASE("a run result carries its verdict through the pipe of a forked sweep", "[sweep][verdict]") {
  const RunResult r = result_of(test::broken_metrics(Broken::agent_lost));
  const RunResult back = decode(encode(r));
  CHECK(sim::to_json(back.verdict) == sim::to_json(r.verdict));
  CHECK_FALSE(back.safe());
}
