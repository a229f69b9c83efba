#pragma once
// The vendor-neutral half of DDS-Security (bus.hpp SecurityConfig): file names, the secure partition
// layout and the drone-id check of received samples. Both backends map exactly these.
#include <string>

#include "swarmsim/bus/bus.hpp"

namespace swarmsim::bus::detail {

// "file:" URIs of the builtin plugins' inputs, all in SecurityConfig::dir.
struct SecurityFiles {
  std::string identity_ca, identity_certificate, private_key;  // authentication (PKI-DH)
  std::string permissions_ca, governance, permissions;         // access control (signed S/MIME)
};
SecurityFiles security_files(const SecurityConfig& s);

// Throws std::invalid_argument naming the field or the missing file.
void validate_security(const BusConfig& c);

// Secured participants: writers in "<partition>/<identity>", readers in "<partition>/*".
std::string secure_publish_partition(const BusConfig& c);
std::string secure_subscribe_partition(const BusConfig& c);

// True if a sample of this type may come from a writer in `writer_partition`: an agent's error
// state, command and status only from "<partition>/agent-<its id>", the plant's and orchestrator's
// status only from theirs; other topics are left to the permissions (only one identity may write them).
bool from_own_writer(const ErrorStateMsg& m, const std::string& writer_partition, const BusConfig& c);
bool from_own_writer(const CommandMsg& m, const std::string& writer_partition, const BusConfig& c);
bool from_own_writer(const StatusMsg& m, const std::string& writer_partition, const BusConfig& c);
template <class T>
bool from_own_writer(const T&, const std::string&, const BusConfig&) { return true; }

}  // namespace swarmsim::bus::detail
