// docs/SECURITY.md's rules at the bus: a secured participant's partition must start with "swarmsim."
// (its permissions name swarmsim.*/...), for both vendors; and Cyclone's one identity per process and
// domain (a second identity in the same process and domain is refused with a message saying so; the
// same identity again, or another domain, is not). Domains 201..203.
#include <catch2/catch.hpp>

#include "security_test_support.hpp"

using namespace swarmsim::security::test;
using swarmsim::bus::BusConfig;
using swarmsim::bus::Vendor;

namespace {

BusConfig secured(Vendor v, int domain, const fs::path& dir, const std::string& identity, const std::string& partition) {
  BusConfig c;
  c.vendor = v;
  c.domain_id = domain;
  c.partition = partition;
  c.max_participants = 8;
  c.security = {dir.string(), identity};
  return c;
}

void partition_rule(Vendor v, int domain) {
  TempDir dir("sec-partition");
  make_security(dir / "sec", 1);
  for (const std::string bad : {"other.run", "swarmsim", "Swarmsim.run", ""}) {
    INFO("partition '" << bad << "'");
    try {
      swarmsim::bus::make_participant(secured(v, domain, dir / "sec", "agent-1", bad));
      FAIL("accepted");
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      CHECK(what.find("BusConfig.partition: '" + bad + "'") != std::string::npos);
      CHECK(what.find("must start with 'swarmsim.'") != std::string::npos);
    }
  }
  CHECK_NOTHROW(swarmsim::bus::make_participant(secured(v, domain, dir / "sec", "agent-1", "swarmsim.run-1")));
}

}  // namespace

TEST_CASE("security: a secured partition must start with swarmsim. (Fast DDS)", "[security][fast]") {
  if (skip_unless_ready({Vendor::fast})) return;
  partition_rule(Vendor::fast, 201);
}

TEST_CASE("security: a secured partition must start with swarmsim. (Cyclone DDS)", "[security][cyclone]") {
  if (skip_unless_ready({Vendor::cyclone})) return;
  partition_rule(Vendor::cyclone, 202);
}

TEST_CASE("security: Cyclone refuses a second identity in one process and domain, not the same one again",
          "[security][cyclone]") {
  if (skip_unless_ready({Vendor::cyclone})) return;
  TempDir dir("sec-identity");
  make_security(dir / "sec", 2);
  const auto first = swarmsim::bus::make_participant(secured(Vendor::cyclone, 203, dir / "sec", "agent-1", "swarmsim.r"));
  try {
    swarmsim::bus::make_participant(secured(Vendor::cyclone, 203, dir / "sec", "agent-2", "swarmsim.r"));
    FAIL("a second identity was accepted");
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    CHECK(what.find("domain 203 already has a participant with another security identity in this process") !=
          std::string::npos);
    CHECK(what.find("one identity per process and domain") != std::string::npos);
  }
  CHECK_NOTHROW(swarmsim::bus::make_participant(secured(Vendor::cyclone, 203, dir / "sec", "agent-1", "swarmsim.r")));
  CHECK_NOTHROW(swarmsim::bus::make_participant(secured(Vendor::cyclone, 201, dir / "sec", "agent-2", "swarmsim.r")));
}
