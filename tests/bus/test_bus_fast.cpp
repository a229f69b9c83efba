// The bus scenarios on the fast backend (domains 150..159; 184 for the TCPv4 transport).
#include "bus_scenarios.hpp"

using namespace swarmsim::bus;
using namespace swarmsim::bus::test;

namespace {
constexpr Vendor kV = Vendor::fast;
}

TEST_CASE("fast: every topic round-trips every field bit for bit", "[bus][fast]") {
  if (skip_unless_built({kV})) return;
  round_trip_all_topics(kV, kV, 150, "fast_round_trip");
}

TEST_CASE("fast: 24 keyed instances all reach one reader", "[bus][fast]") {
  if (skip_unless_built({kV})) return;
  keyed_instances(kV, kV, 151, "fast_keyed");
}

TEST_CASE("fast: reliable KEEP_LAST delivers 1000 samples in order", "[bus][fast]") {
  if (skip_unless_built({kV})) return;
  reliable_in_order(kV, kV, 152, "fast_in_order");
}

TEST_CASE("fast: partitions of one domain never see each other", "[bus][fast]") {
  if (skip_unless_built({kV})) return;
  partitions_isolated(kV, 153, "fast_partitions");
}

TEST_CASE("fast: a late reader gets the transient-local RunControl", "[bus][fast]") {
  if (skip_unless_built({kV})) return;
  late_joiner_gets_control(kV, kV, 154, "fast_late");
}

TEST_CASE("fast: best-effort writers do not match reliable readers", "[bus][fast]") {
  if (skip_unless_built({kV})) return;
  reliability_request_offer(kV, kV, 155, "fast_request_offer");
}

TEST_CASE("fast: strings longer than kMaxStringLength are refused", "[bus][fast]") {
  if (skip_unless_built({kV})) return;
  long_strings_refused(kV, 156, "fast_strings");
}

TEST_CASE("fast: participant GUIDs are 32 hex digits and distinct", "[bus][fast]") {
  if (skip_unless_built({kV})) return;
  guids_distinct(kV, 157, "fast_guid");
}

TEST_CASE("fast: the deadline names the key that fell silent, and only it", "[bus][fast][timing]") {
  if (skip_unless_built({kV})) return;
  deadline_names_the_silent_key(kV, kV, 158, "fast_deadline");
}

// Two TCP participants of one process never connect (Fast DDS 2.9), so the bus refuses the second one by
// name; test_bus_processes covers TCP delivery between processes.
TEST_CASE("fast over TCPv4: a second TCP participant in one process is refused", "[bus][fast][tcp]") {
  if (skip_unless_built({kV})) return;
  auto first = make_participant(config_for(kV, 184, "fast_tcp_one", 4, FastTransport::tcp));
  CHECK_THROWS_WITH(make_participant(config_for(kV, 184, "fast_tcp_one", 4, FastTransport::tcp)),
                    Catch::Contains("second TCP participant in one process"));
  first.reset();  // the index is free again
  std::unique_ptr<Participant> again;
  CHECK_NOTHROW(again = make_participant(config_for(kV, 184, "fast_tcp_one", 4, FastTransport::tcp)));
  REQUIRE(again);
  CHECK(again->vendor() == kV);
  CHECK(again->config().fast_transport == FastTransport::tcp);
  CHECK(again->guid().size() == 32);
  // ... and taken again: while it lives, another TCP participant is refused as before.
  CHECK_THROWS_WITH(make_participant(config_for(kV, 184, "fast_tcp_one", 4, FastTransport::tcp)),
                    Catch::Contains("second TCP participant in one process"));
}

TEST_CASE("fast: wait(timeout, n) wakes once n samples are there, not at the first", "[bus][fast][timing]") {
  if (skip_unless_built({kV})) return;
  wait_counts_samples(kV, kV, 159, "fast_wait_count");
}
