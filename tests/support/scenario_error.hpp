#pragma once
// The check every scenario-format test makes of a bad file: loading `yaml` (named `file`) throws a
// ScenarioError that names the file, the line and the key, in its fields and in its message
// ("file:line: ... key: reason"), and whose message contains every reason.
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "swarmsim/scenario/load.hpp"

namespace swarmsim::test {

inline void require_scenario_error(const std::string& yaml, const std::string& file, const std::string& key,
                                   int line, const std::vector<std::string>& reasons) {
  INFO("yaml:\n" << yaml);
  try {
    load_scenario_string(yaml, file);
    FAIL("no ScenarioError for " << key);
  } catch (const ScenarioError& e) {
    const std::string what = e.what();
    INFO("what(): " << what);
    CHECK(e.file == file);
    CHECK(e.key == key);
    CHECK(e.line == line);
    CHECK(what.rfind(file + ":" + std::to_string(line) + ":", 0) == 0);
    CHECK(what.find(": " + key + ": ") != std::string::npos);
    for (const auto& reason : reasons) CHECK(what.find(reason) != std::string::npos);
  }
}

}  // namespace swarmsim::test
