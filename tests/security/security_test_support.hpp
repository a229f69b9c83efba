#pragma once
// Helpers of the DDS-Security tests (on top of tests/dds's processes and temp dirs): scripts/make-security.sh,
// hostile variants of its files (another CA, forged and expired permissions) made with openssl, secured configs.
// Domains of these tests: test_security_run 130..132 and 200, test_security_hostile 133..134,
// test_security_wire 135..138, test_security_rules 201..203.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

#include "../dds/dds_test_support.hpp"
#include "skip.hpp"
#include "swarmsim/bus/bus.hpp"

namespace swarmsim::security::test {

using namespace swarmsim::dds::test;  // TempDir, Process, read_file, write_file, swarm runs

inline const std::string kMakeSecurity = std::string(SWARMSIM_SOURCE_DIR) + "/scripts/make-security.sh";

inline std::string sh_quote(const fs::path& p) { return "'" + p.string() + "'"; }

// Runs a shell command (openssl and the script end by themselves); throws with the command if it fails.
inline void shell(const std::string& cmd) {
  const int st = std::system((cmd + " >/dev/null 2>&1").c_str());
  if (st == -1 || !WIFEXITED(st) || WEXITSTATUS(st) != 0) throw std::runtime_error("failed: " + cmd);
}

// True (SKIPPED; a FAIL in CI for a configured vendor) unless every vendor is built and openssl, which
// make-security.sh and sign() run, is on the PATH.
inline bool skip_unless_ready(std::initializer_list<bus::Vendor> vendors) {
  if (swarmsim::test::skip_unless_built(vendors)) return true;
  if (std::system("openssl version >/dev/null 2>&1") != 0)
    return swarmsim::test::missing("openssl not found (make-security.sh needs it)", true);
  return false;
}

// scripts/make-security.sh DIR N (plant, orchestrator, agent-1..agent-N).
inline void make_security(const fs::path& dir, int n, const std::string& env = "") {
  shell(env + " " + sh_quote(kMakeSecurity) + " " + sh_quote(dir) + " " + std::to_string(n));
}

// A copy of `from` (every file) in `to`.
inline void copy_dir(const fs::path& from, const fs::path& to) {
  fs::create_directories(to);
  for (const auto& e : fs::directory_iterator(from)) fs::copy_file(e.path(), to / e.path().filename());
}

// Signs `xml` with the CA of `ca_dir` into `out` (S/MIME, as make-security.sh does).
inline void sign(const fs::path& xml, const fs::path& out, const fs::path& ca_dir) {
  shell("openssl smime -sign -text -in " + sh_quote(xml) + " -out " + sh_quote(out) + " -signer " +
        sh_quote(ca_dir / "ca.pem") + " -inkey " + sh_quote(ca_dir / "ca.key"));
}

// Replaces the first occurrence of `what`; throws if absent.
inline std::string replace_once(std::string text, const std::string& what, const std::string& with) {
  const auto at = text.find(what);
  if (at == std::string::npos) throw std::runtime_error("'" + what + "' not found");
  return text.replace(at, what.size(), with);
}

// A secured config on the loopback network; partitions of secured runs start with "swarmsim.".
inline bus::BusConfig secured(bus::Vendor v, int domain, const std::string& test, const fs::path& dir,
                              const std::string& identity) {
  bus::BusConfig c;
  c.vendor = v;
  c.domain_id = domain;
  c.partition = "swarmsim." + test + "_" + std::to_string(::getpid());
  c.max_participants = 12;
  c.security = {dir.string(), identity};
  return c;
}

}  // namespace swarmsim::security::test
