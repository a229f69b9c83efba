// The bus scenarios on the memory backend (domains 140..149).
#include "bus_scenarios.hpp"

using namespace swarmsim::bus;
using namespace swarmsim::bus::test;

namespace {
constexpr Vendor kV = Vendor::memory;
}

TEST_CASE("memory: every topic round-trips every field bit for bit", "[bus][memory]") {
  if (skip_unless_built({kV})) return;
  round_trip_all_topics(kV, kV, 140, "memory_round_trip");
}

TEST_CASE("memory: 24 keyed instances all reach one reader", "[bus][memory]") {
  if (skip_unless_built({kV})) return;
  keyed_instances(kV, kV, 141, "memory_keyed");
}

TEST_CASE("memory: reliable KEEP_LAST delivers 1000 samples in order", "[bus][memory]") {
  if (skip_unless_built({kV})) return;
  reliable_in_order(kV, kV, 142, "memory_in_order");
}

TEST_CASE("memory: partitions of one domain never see each other", "[bus][memory]") {
  if (skip_unless_built({kV})) return;
  partitions_isolated(kV, 143, "memory_partitions");
}

TEST_CASE("memory: a late reader gets the transient-local RunControl", "[bus][memory]") {
  if (skip_unless_built({kV})) return;
  late_joiner_gets_control(kV, kV, 144, "memory_late");
}

TEST_CASE("memory: best-effort writers do not match reliable readers", "[bus][memory]") {
  if (skip_unless_built({kV})) return;
  reliability_request_offer(kV, kV, 145, "memory_request_offer");
}

TEST_CASE("memory: strings longer than kMaxStringLength are refused", "[bus][memory]") {
  if (skip_unless_built({kV})) return;
  long_strings_refused(kV, 146, "memory_strings");
}

TEST_CASE("memory: participant GUIDs are 32 hex digits and distinct", "[bus][memory]") {
  if (skip_unless_built({kV})) return;
  guids_distinct(kV, 147, "memory_guid");
}

TEST_CASE("memory: the deadline names the key that fell silent, and only it", "[bus][memory][timing]") {
  if (skip_unless_built({kV})) return;
  deadline_names_the_silent_key(kV, kV, 148, "memory_deadline");
}

TEST_CASE("memory: wait(timeout, n) wakes once n samples are there, not at the first", "[bus][memory][timing]") {
  if (skip_unless_built({kV})) return;
  wait_counts_samples(kV, kV, 149, "memory_wait_count");
}
