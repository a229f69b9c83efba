// The scenario `links:` section: presets, field overrides, per-pair overrides, and errors that
// name file, line and key path.
#include <catch2/catch.hpp>
#include <yaml-cpp/yaml.h>

#include "swarmsim/netem/presets.hpp"
#include "swarmsim/scenario/links_yaml.hpp"

using namespace swarmsim;
using netem::LinkConfig;

namespace {
// The document's `links:` map, as the scenario parser hands it over.
netem::LinksSpec parse(const std::string& doc) {
  const YAML::Node root = YAML::Load(doc);
  return parse_links(YamlMap(root["links"], "test.yaml", "links"));
}
std::string error_of(const std::string& doc) {
  try {
    parse(doc);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "<no error>";
}
}  // namespace

TEST_CASE("links: a preset name, a map with overrides, per-pair overrides", "[netem][yaml]") {
  SECTION("absent default is ideal") {
    const auto s = parse("links: {}\n");
    CHECK(s.default_link == netem::preset("ideal"));
    CHECK(s.overrides.empty());
  }
  SECTION("bare preset name") {
    CHECK(parse("links:\n  default: thesis-tcp\n").default_link == netem::preset("thesis-tcp"));
  }
  SECTION("map: preset plus fields") {
    const auto s = parse(
        "links:\n"
        "  default:\n"
        "    preset: thesis-udp\n"
        "    delay: 0.1\n"
        "    jitter: {dist: pareto, scale: 0.01, shape: 1.5}\n"
        "    burst: {p_good_to_bad: 0.01, p_bad_to_good: 0.2}\n"
        "    dropouts: [{at: 22, duration: 0.3}]\n"
        "    quantisation: none\n");
    LinkConfig want = netem::preset("thesis-udp");
    want.delay_s = 0.1;
    want.jitter = {};
    want.jitter.dist = netem::JitterDist::pareto;
    want.jitter.scale_s = 0.01;
    want.jitter.shape = 1.5;
    want.burst = {0.01, 0.2, 0.0, 1.0};
    want.dropouts = {{22.0, 0.3}};
    want.quant = {};
    CHECK(s.default_link == want);
  }
  SECTION("overrides: with a preset, or on top of the default; section stale/initial for all") {
    const auto s = parse(
        "links:\n"
        "  default: thesis-tcp\n"
        "  overrides:\n"
        "    - {from: 1, to: 2, preset: ideal}\n"
        "    - {from: 2, to: 1, preset: thesis-tcp, delay: 0.4, loss: 0.05}\n"
        "    - {from: 3, to: 1, delay: 0.3, stale: predict}\n"
        "  stale: hold\n"
        "  initial: none\n");
    LinkConfig tcp = netem::preset("thesis-tcp");
    tcp.stale = netem::StalePolicy::hold;
    tcp.initial = netem::Initial::none;
    CHECK(s.default_link == tcp);
    CHECK(s.for_link(1, 3) == tcp);
    LinkConfig ideal = netem::preset("ideal");
    ideal.stale = netem::StalePolicy::hold;
    ideal.initial = netem::Initial::none;
    CHECK(s.for_link(1, 2) == ideal);
    LinkConfig slow = tcp;
    slow.delay_s = 0.4;
    slow.loss = 0.05;
    CHECK(s.for_link(2, 1) == slow);
    LinkConfig predict = tcp;
    predict.delay_s = 0.3;
    predict.stale = netem::StalePolicy::predict;  // the link's own setting wins
    predict.preset = "custom";                     // fields without a preset: a link of its own
    CHECK(s.for_link(3, 1) == predict);
  }
  SECTION("a plain map (no preset) is a custom link whose stale policy is hold, not a preset's") {
    const auto s = parse("links:\n  default: {delay: 0.15, loss: 0.05}\n");
    CHECK(s.default_link.preset == "custom");
    CHECK(s.default_link.stale == netem::StalePolicy::hold);
    CHECK(s.default_link.delay_s == 0.15);
    CHECK(netem::preset("thesis-tcp").stale == netem::StalePolicy::zero);  // measured (4.2.3): kept
  }
}

TEST_CASE("links: every error names file, line and key", "[netem][yaml]") {
  using Catch::Contains;
  CHECK_THAT(error_of("links:\n  default: thesis-tcpp\n"),
             Contains("test.yaml:2:") && Contains("links.default") && Contains("thesis-tcp-backlog"));
  CHECK_THAT(error_of("links:\n  default: {preset: nope}\n"),
             Contains("test.yaml:2:") && Contains("links.default.preset"));
  CHECK_THAT(error_of("links:\n  default:\n    delay: 0.1\n    delai: 0.2\n"),
             Contains("test.yaml:4:") && Contains("links.default.delai: unknown key"));
  CHECK_THAT(error_of("links:\n  default: {delay: -0.1}\n"),
             Contains("test.yaml:2:") && Contains("links.default.delay"));
  CHECK_THAT(error_of("links:\n  default:\n    loss: 1.5\n"),
             Contains("test.yaml:3:") && Contains("links.default.loss") && Contains("[0, 1]"));
  CHECK_THAT(error_of("links:\n  default:\n    burst: {p_good_to_bad: 0.1, p_bad_to_good: 2}\n"),
             Contains("test.yaml:3:") && Contains("links.default.burst.p_bad_to_good"));
  CHECK_THAT(error_of("links:\n  default:\n    mode: reliable_fifo\n    service_rate: -1\n"),
             Contains("test.yaml:4:") && Contains("links.default.service_rate"));
  CHECK_THAT(error_of("links:\n  default:\n    jitter: {dist: uniform, sigma: 0.1}\n"),
             Contains("test.yaml:3:") && Contains("links.default.jitter.a: missing"));  // a, b required
  CHECK_THAT(error_of("links:\n  default:\n    jitter: {dist: normal, sigma: 0.1, a: 0}\n"),
             Contains("links.default.jitter.a: unknown key"));
  // Cross-field errors from netem::check() point at the field when it was given...
  CHECK_THAT(error_of("links:\n  default:\n    preset: thesis-udp\n    backlog: 1.0\n"),
             Contains("test.yaml:4:") && Contains("links.default.backlog") && Contains("reliable_fifo"));
  // ...and say when the bad value came from the preset.
  CHECK_THAT(error_of("links:\n  default:\n    preset: thesis-tcp-backlog\n    service_rate: 0\n"),
             Contains("links.default.service_rate"));
  CHECK_THAT(error_of("links:\n  default:\n    preset: thesis-tcp-backlog\n    mode: best_effort\n"),
             Contains("test.yaml:3:") && Contains("links.default.backlog: needs mode reliable_fifo") &&
                 Contains("preset 'thesis-tcp-backlog'"));
  CHECK_THAT(error_of("links:\n  overrides:\n    - {from: 2, to: 2}\n"),
             Contains("test.yaml:3:") && Contains("links.overrides[0].to") && Contains("different"));
  CHECK_THAT(error_of("links:\n  overrides:\n    - {from: 1, to: 2}\n    - {from: 1, to: 2, delay: 1}\n"),
             Contains("test.yaml:4:") && Contains("links.overrides[1].from") && Contains("line 3"));
  CHECK_THAT(error_of("links:\n  overrides:\n    - {to: 2}\n"), Contains("links.overrides[0].from"));
  CHECK_THAT(error_of("links:\n  overrides: {from: 1}\n"), Contains("links.overrides"));
  CHECK_THAT(error_of("links:\n  stale: sometimes\n"), Contains("links.stale") && Contains("predict"));
  CHECK_THAT(error_of("links:\n  default: ideal\n  extra: 1\n"), Contains("links.extra: unknown key"));
  CHECK_THAT(error_of("links:\n  default:\n    dropouts: [{at: 1, duration: 0}]\n"),
             Contains("links.default.dropouts[0].duration"));
  // The exchange's limits (docs/NETEM.md, Exchange): a range is >= 0, send_every a whole number >= 1.
  CHECK_THAT(error_of("links:\n  default:\n    range: -1\n"), Contains("test.yaml:3:") && Contains("links.default.range"));
  CHECK_THAT(error_of("links:\n  default:\n    send_every: 0\n"),
             Contains("test.yaml:3:") && Contains("links.default.send_every"));
  CHECK_THAT(error_of("links:\n  overrides:\n    - {from: 1, to: 2, send_every: 2.5}\n"),
             Contains("test.yaml:3:") && Contains("links.overrides[0].send_every") && Contains("whole number"));
}
