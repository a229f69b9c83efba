// The bus scenarios on the cyclone backend (domains 160..169).
#include "bus_scenarios.hpp"

using namespace swarmsim::bus;
using namespace swarmsim::bus::test;

namespace {
constexpr Vendor kV = Vendor::cyclone;
}

TEST_CASE("cyclone: every topic round-trips every field bit for bit", "[bus][cyclone]") {
  if (skip_unless_built({kV})) return;
  round_trip_all_topics(kV, kV, 160, "cyclone_round_trip");
}

TEST_CASE("cyclone: 24 keyed instances all reach one reader", "[bus][cyclone]") {
  if (skip_unless_built({kV})) return;
  keyed_instances(kV, kV, 161, "cyclone_keyed");
}

TEST_CASE("cyclone: reliable KEEP_LAST delivers 1000 samples in order", "[bus][cyclone]") {
  if (skip_unless_built({kV})) return;
  reliable_in_order(kV, kV, 162, "cyclone_in_order");
}

TEST_CASE("cyclone: partitions of one domain never see each other", "[bus][cyclone]") {
  if (skip_unless_built({kV})) return;
  partitions_isolated(kV, 163, "cyclone_partitions");
}

TEST_CASE("cyclone: a late reader gets the transient-local RunControl", "[bus][cyclone]") {
  if (skip_unless_built({kV})) return;
  late_joiner_gets_control(kV, kV, 164, "cyclone_late");
}

TEST_CASE("cyclone: best-effort writers do not match reliable readers", "[bus][cyclone]") {
  if (skip_unless_built({kV})) return;
  reliability_request_offer(kV, kV, 165, "cyclone_request_offer");
}

TEST_CASE("cyclone: strings longer than kMaxStringLength are refused", "[bus][cyclone]") {
  if (skip_unless_built({kV})) return;
  long_strings_refused(kV, 166, "cyclone_strings");
}

TEST_CASE("cyclone: participant GUIDs are 32 hex digits and distinct", "[bus][cyclone]") {
  if (skip_unless_built({kV})) return;
  guids_distinct(kV, 167, "cyclone_guid");
}

TEST_CASE("cyclone: the deadline names the key that fell silent, and only it", "[bus][cyclone][timing]") {
  if (skip_unless_built({kV})) return;
  deadline_names_the_silent_key(kV, kV, 168, "cyclone_deadline");
}

TEST_CASE("cyclone: wait(timeout, n) wakes once n samples are there, not at the first", "[bus][cyclone][timing]") {
  if (skip_unless_built({kV})) return;
  wait_counts_samples(kV, kV, 169, "cyclone_wait_count");
}
