// Configuration parsing and validation of the bus (no DDS traffic).
#include <catch2/catch.hpp>

#include <stdexcept>

#include "swarmsim/bus/bus.hpp"

using namespace swarmsim::bus;

namespace {
std::string what_of(const BusConfig& c) {
  try {
    make_participant(c);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("parse_vendor accepts the three names and lists them otherwise", "[bus]") {
  CHECK(parse_vendor("fast") == Vendor::fast);
  CHECK(parse_vendor("cyclone") == Vendor::cyclone);
  CHECK(parse_vendor("memory") == Vendor::memory);
  CHECK_THROWS_WITH(parse_vendor("Fast"), Catch::Contains("'Fast'") && Catch::Contains("fast, cyclone, memory"));
  for (Vendor v : {Vendor::fast, Vendor::cyclone, Vendor::memory}) CHECK(parse_vendor(to_string(v)) == v);
}

TEST_CASE("parse_qos_profile maps the link profiles to KEEP_LAST QoS", "[bus]") {
  CHECK(parse_qos_profile("lockstep") == QosProfile{Reliability::reliable, 64});
  CHECK(parse_qos_profile("tcp-like") == QosProfile{Reliability::reliable, 200});
  CHECK(parse_qos_profile("udp-like") == QosProfile{Reliability::best_effort, 1});
  CHECK_THROWS_WITH(parse_qos_profile("tcp"), Catch::Contains("lockstep, tcp-like, udp-like"));
}

TEST_CASE("make_participant rejects bad configs naming the field", "[bus]") {
  BusConfig c;
  c.vendor = Vendor::memory;
  c.domain_id = 231;
  CHECK_THAT(what_of(c), Catch::Contains("BusConfig.domain_id") && Catch::Contains("231"));
  c.domain_id = 5;
  c.max_participants = 0;
  CHECK_THAT(what_of(c), Catch::Contains("BusConfig.max_participants"));
  c.max_participants = 4;
  c.qos.depth = 0;
  CHECK_THAT(what_of(c), Catch::Contains("QosProfile.depth"));
  c.qos = QosProfile::lockstep();
  c.partition = "run*";
  CHECK_THAT(what_of(c), Catch::Contains("BusConfig.partition"));
}

TEST_CASE("parse_fast_transport accepts udp, udp-shm, tcp and lists them otherwise", "[bus]") {
  for (FastTransport t : {FastTransport::udp, FastTransport::udp_shm, FastTransport::tcp})
    CHECK(parse_fast_transport(to_string(t)) == t);
  CHECK(parse_fast_transport("tcp") == FastTransport::tcp);
  CHECK_THROWS_WITH(parse_fast_transport("shm"), Catch::Contains("'shm'") && Catch::Contains("udp, udp-shm, tcp"));
}

TEST_CASE("the Fast DDS TCP transport is refused where it cannot work", "[bus]") {
  BusConfig c;
  c.domain_id = 5;
  c.fast_transport = FastTransport::tcp;
  c.vendor = Vendor::cyclone;  // Cyclone speaks UDPv4 only: it would never reach a Fast DDS TCP peer
  CHECK_THAT(what_of(c), Catch::Contains("BusConfig.fast_transport") && Catch::Contains("Cyclone"));
  c.vendor = Vendor::fast;
  c.network = Network::system;  // TCP peers are found only at the loopback listening ports
  CHECK_THAT(what_of(c), Catch::Contains("BusConfig.fast_transport") && Catch::Contains("loopback"));
}

TEST_CASE("a data-topic QoS override applies per endpoint", "[bus]") {
  BusConfig c;
  c.vendor = Vendor::memory;
  c.domain_id = 139;
  c.partition = "qos_override";
  auto p = make_participant(c);
  CHECK_THROWS_AS(p->writer<ErrorStateMsg>(QosProfile{Reliability::reliable, 0}), std::invalid_argument);
  CHECK(p->config().qos == QosProfile::lockstep());
}
