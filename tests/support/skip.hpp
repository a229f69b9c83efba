#pragma once
// SKIPPED instead of a silent PASS (issue #11): a test case that cannot run here calls skip(reason) and
// returns; skip_main.cpp then exits with kSkipReturnCode (CTest's SKIP_RETURN_CODE) if nothing failed, after
// printing every reason. In CI (environment variable CI set) a capability the build configured but that is
// missing at run time is a failure, not a skip (require_or_skip).
#include <catch2/catch.hpp>

#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "swarmsim/bus/bus.hpp"

#ifndef SWARMSIM_TEST_WITH_FASTDDS  // the CMake options, set by tests/CMakeLists.txt (swarmsim_skip_executable)
#error "SWARMSIM_TEST_WITH_FASTDDS/CYCLONEDDS (0 or 1) must be defined"
#endif

namespace swarmsim::test {

inline constexpr int kSkipReturnCode = 77;  // SKIP_RETURN_CODE of every test built with skip_main.cpp

inline std::vector<std::string>& skip_reasons() {
  static std::vector<std::string> reasons;
  return reasons;
}

// CI set and not "0"/"false" (GitHub Actions, GitLab and most runners set CI=true).
inline bool in_ci() {
  const char* ci = std::getenv("CI");
  if (!ci || !*ci) return false;
  const std::string v = ci;
  return v != "0" && v != "false" && v != "FALSE";
}

// Records that the current test case did not run, and why; always true (`if (skip(...)) return;`).
inline bool skip(const std::string& reason) {
  const std::string what = Catch::getResultCapture().getCurrentTestName() + ": " + reason;
  std::cout << "SKIPPED: " << what << std::endl;
  skip_reasons().push_back(what);
  return true;
}

// A missing capability: FAIL in CI when the build configured it (the test is meant to run there), else skip.
// Returns true when the caller must return (skipped).
inline bool missing(const std::string& reason, bool configured) {
  if (configured && in_ci()) FAIL("CI is set and this was configured, so it must be available: " << reason);
  return skip(reason);
}

// Whether the build configured vendor v (SWARMSIM_WITH_FASTDDS/CYCLONEDDS=ON); memory always is.
inline bool configured(bus::Vendor v) {
  switch (v) {
    case bus::Vendor::fast: return SWARMSIM_TEST_WITH_FASTDDS != 0;
    case bus::Vendor::cyclone: return SWARMSIM_TEST_WITH_CYCLONEDDS != 0;
    default: return true;
  }
}

// True (the case skipped, or failed in CI if the vendor was configured yet is not in swarmsim_bus) when a
// vendor the test needs is not built into this binary.
inline bool skip_unless_built(std::initializer_list<bus::Vendor> vendors) {
  for (bus::Vendor v : vendors)
    if (!bus::vendor_available(v))
      return missing(std::string("vendor ") + bus::to_string(v) +
                         (configured(v) ? " configured (SWARMSIM_WITH_*=ON) but not in swarmsim_bus"
                                        : " not built (SWARMSIM_WITH_FASTDDS/CYCLONEDDS=OFF)"),
                     configured(v));
  return false;
}

// main's exit code: Catch's (failures) if any failed, else 77 if any case skipped, else 0.
inline int exit_code(int catch_result) {
  if (catch_result != 0 || skip_reasons().empty()) return catch_result;
  std::cout << "SKIPPED (exit " << kSkipReturnCode << "), " << skip_reasons().size() << " test case(s) did not run:\n";
  for (const auto& r : skip_reasons()) std::cout << "  " << r << "\n";
  return kSkipReturnCode;
}

}  // namespace swarmsim::test
