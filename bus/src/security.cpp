#include "security.hpp"

#include <filesystem>
#include <stdexcept>

namespace swarmsim::bus::detail {

namespace {

std::string uri(const SecurityConfig& s, const std::string& name) {
  return "file://" + (std::filesystem::absolute(s.dir) / name).string();  // Fast DDS needs "file://"
}

std::string agent_partition(std::int32_t id, const BusConfig& c) {
  return c.partition + "/agent-" + std::to_string(id);
}

bool valid_identity(const std::string& id) {
  if (id == "plant" || id == "orchestrator") return true;
  if (id.rfind("agent-", 0) != 0 || id.size() == 6 || id.size() > 16) return false;
  return id.find_first_not_of("0123456789", 6) == std::string::npos;
}

}  // namespace

SecurityFiles security_files(const SecurityConfig& s) {
  return {uri(s, "ca.pem"), uri(s, s.identity + ".pem"), uri(s, s.identity + ".key"),
          uri(s, "ca.pem"), uri(s, "governance.p7s"), uri(s, s.identity + ".permissions.p7s")};
}

void validate_security(const BusConfig& c) {
  const SecurityConfig& s = c.security;
  if (!s.enabled()) return;
  if (c.vendor == Vendor::memory)
    throw std::invalid_argument("BusConfig.security: the memory bus has no DDS-Security (use fast or cyclone)");
  if (!valid_identity(s.identity))
    throw std::invalid_argument("BusConfig.security.identity: '" + s.identity +
                                "' is not plant, orchestrator or agent-<drone id>");
  if (c.partition.rfind("swarmsim.", 0) != 0)
    throw std::invalid_argument("BusConfig.partition: '" + c.partition +
                                "': a secured participant's partition must start with 'swarmsim.' (its permissions name swarmsim.*)");
  for (const std::string& f : {std::string("ca.pem"), std::string("governance.p7s"), s.identity + ".pem",
                               s.identity + ".key", s.identity + ".permissions.p7s"}) {
    const auto p = std::filesystem::path(s.dir) / f;
    if (!std::filesystem::is_regular_file(p))
      throw std::invalid_argument("BusConfig.security.dir: " + p.string() +
                                  " does not exist (make it with scripts/make-security.sh)");
  }
}

std::string secure_publish_partition(const BusConfig& c) { return c.partition + "/" + c.security.identity; }
std::string secure_subscribe_partition(const BusConfig& c) { return c.partition + "/*"; }

bool from_own_writer(const ErrorStateMsg& m, const std::string& writer_partition, const BusConfig& c) {
  return writer_partition == agent_partition(m.id, c);
}

bool from_own_writer(const CommandMsg& m, const std::string& writer_partition, const BusConfig& c) {
  return writer_partition == agent_partition(m.id, c);
}

bool from_own_writer(const StatusMsg& m, const std::string& writer_partition, const BusConfig& c) {
  switch (m.kind) {
    case ProcessKind::agent: return writer_partition == agent_partition(m.id, c);
    case ProcessKind::plant: return writer_partition == c.partition + "/plant";
    case ProcessKind::orchestrator: return writer_partition == c.partition + "/orchestrator";
  }
  return false;
}

}  // namespace swarmsim::bus::detail
