// Config validation names the offending field; sweep keys reach every numeric field.
#include <catch2/catch.hpp>
#include <stdexcept>

#include "swarmsim/netem/link.hpp"
#include "swarmsim/netem/link_config.hpp"

using namespace swarmsim::netem;

namespace {
std::string error_key(const LinkConfig& c) {
  const auto e = check(c);
  return e ? e->key : std::string();
}
}  // namespace

TEST_CASE("check() rejects each kind of bad value, naming the field", "[netem][config]") {
  CHECK(error_key(LinkConfig{}).empty());
  LinkConfig c;
  c.delay_s = -0.1;
  CHECK(error_key(c) == "delay");
  c = {};
  c.loss = 1.5;
  CHECK(error_key(c) == "loss");
  c = {};
  c.burst.p_good_to_bad = -0.1;
  CHECK(error_key(c) == "burst.p_good_to_bad");
  c = {};
  c.burst.p_good_to_bad = 0.1;  // bad state absorbing
  CHECK(error_key(c) == "burst.p_bad_to_good");
  c = {};
  c.jitter.sigma_s = 0.01;  // dist is none: would be ignored
  CHECK(error_key(c) == "jitter.sigma");
  c = {};
  c.jitter.dist = JitterDist::uniform;
  c.jitter.a_s = -0.01;  // delay + a < 0
  CHECK(error_key(c) == "jitter.a");
  c = {};
  c.jitter.dist = JitterDist::pareto;
  c.jitter.scale_s = 0.01;
  CHECK(error_key(c) == "jitter.shape");
  c = {};
  c.dropouts = {{1.0, 0.1}, {2.0, 0.0}};
  CHECK(error_key(c) == "dropouts[1].duration");
  c = {};
  c.random_dropouts.rate_hz = 1.0;
  CHECK(error_key(c) == "random_dropouts.mean_duration");
  c = {};
  c.service_rate_hz = -1.0;
  CHECK(error_key(c) == "service_rate");
  c = {};
  c.backlog_s = 1.0;  // best_effort
  CHECK(error_key(c) == "backlog");
  c = {};
  c.mode = Mode::reliable_fifo;
  c.backlog_s = 1.0;  // no service rate: the backlog would be served instantly
  CHECK(error_key(c) == "service_rate");
  c = {};
  c.mode = Mode::reliable_fifo;
  c.loss = 1.0;  // nothing would ever get through
  CHECK(error_key(c) == "loss");
  c = {};
  c.mode = Mode::reliable_fifo;
  c.rto_s = 0.0;
  CHECK(error_key(c) == "rto");
  c = {};
  c.drift = -0.1;
  CHECK(error_key(c) == "drift");
  c = {};
  c.delay_s = std::numeric_limits<double>::quiet_NaN();
  CHECK(error_key(c) == "delay");
}

TEST_CASE("validate and the Link constructor throw with the field's name", "[netem][config]") {
  LinkConfig c;
  c.loss = 2.0;
  CHECK_THROWS_WITH(validate(c), Catch::Contains("loss"));
  CHECK_THROWS_AS(Link(c, 1, 0.005), std::invalid_argument);
  CHECK_THROWS_WITH(Link(LinkConfig{}, 1, 0.0), Catch::Contains("tick"));
}

TEST_CASE("every sweep key sets its own field", "[netem][config]") {
  for (const std::string& key : sweep_keys()) {
    LinkConfig c;
    REQUIRE(set_field(c, key, 0.123));
    INFO(key);
    CHECK_FALSE(c == LinkConfig{});
    // Distinct keys set distinct fields: setting another key to the same value gives another config.
    for (const std::string& other : sweep_keys()) {
      if (other == key) continue;
      LinkConfig d;
      set_field(d, other, 0.123);
      REQUIRE_FALSE(c == d);
    }
  }
  LinkConfig c;
  CHECK_FALSE(set_field(c, "delay_s", 1.0));
  CHECK(set_field(c, "delay", 0.1));
  CHECK(c.delay_s == 0.1);
  CHECK(set_field(c, "loss", 0.05));
  CHECK(c.loss == 0.05);
}

TEST_CASE("enum names round trip", "[netem][config]") {
  for (auto m : {Mode::best_effort, Mode::reliable_fifo}) CHECK(parse_mode(to_string(m)) == m);
  for (auto d : {JitterDist::none, JitterDist::uniform, JitterDist::normal, JitterDist::lognormal,
                 JitterDist::pareto})
    CHECK(parse_jitter_dist(to_string(d)) == d);
  for (auto s : {StalePolicy::zero, StalePolicy::hold, StalePolicy::predict})
    CHECK(parse_stale(to_string(s)) == s);
  for (auto i : {Initial::preroll, Initial::none}) CHECK(parse_initial(to_string(i)) == i);
  CHECK_FALSE(parse_mode("tcp").has_value());
}
