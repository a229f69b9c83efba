// Fast DDS <-> Cyclone DDS in one process over RTPS/UDPv4 on loopback (domains 170..179).
#include "bus_scenarios.hpp"

using namespace swarmsim::bus;
using namespace swarmsim::bus::test;

namespace {
constexpr Vendor kF = Vendor::fast;
constexpr Vendor kC = Vendor::cyclone;
}  // namespace

TEST_CASE("mixed: Fast DDS writers reach Cyclone readers bit for bit", "[bus][mixed]") {
  if (skip_unless_built({kF, kC})) return;
  round_trip_all_topics(kF, kC, 170, "mixed_f2c");
}

TEST_CASE("mixed: Cyclone writers reach Fast DDS readers bit for bit", "[bus][mixed]") {
  if (skip_unless_built({kF, kC})) return;
  round_trip_all_topics(kC, kF, 171, "mixed_c2f");
}

TEST_CASE("mixed: 24 keyed instances cross vendors both ways", "[bus][mixed]") {
  if (skip_unless_built({kF, kC})) return;
  SECTION("Fast DDS -> Cyclone") { keyed_instances(kF, kC, 172, "mixed_keyed_f2c"); }
  SECTION("Cyclone -> Fast DDS") { keyed_instances(kC, kF, 173, "mixed_keyed_c2f"); }
}

TEST_CASE("mixed: reliable 1000 in order across vendors both ways", "[bus][mixed]") {
  if (skip_unless_built({kF, kC})) return;
  SECTION("Fast DDS -> Cyclone") { reliable_in_order(kF, kC, 174, "mixed_order_f2c"); }
  SECTION("Cyclone -> Fast DDS") { reliable_in_order(kC, kF, 175, "mixed_order_c2f"); }
}

TEST_CASE("mixed: transient-local control reaches a late reader of the other vendor", "[bus][mixed]") {
  if (skip_unless_built({kF, kC})) return;
  SECTION("Fast DDS -> Cyclone") { late_joiner_gets_control(kF, kC, 176, "mixed_late_f2c"); }
  SECTION("Cyclone -> Fast DDS") { late_joiner_gets_control(kC, kF, 177, "mixed_late_c2f"); }
}

TEST_CASE("mixed: wait(timeout, n) counts samples from the other vendor", "[bus][mixed][timing]") {
  if (skip_unless_built({kF, kC})) return;
  SECTION("Fast DDS -> Cyclone") { wait_counts_samples(kF, kC, 178, "mixed_wait_f2c"); }
  SECTION("Cyclone -> Fast DDS") { wait_counts_samples(kC, kF, 179, "mixed_wait_c2f"); }
}
