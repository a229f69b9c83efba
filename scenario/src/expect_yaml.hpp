#pragma once
// The `expect:` section: read (strict), written back, checked against the drones.
#include <ostream>

#include "scenario_validate.hpp"
#include "swarmsim/scenario/expect.hpp"
#include "swarmsim/scenario/yaml_reader.hpp"

namespace swarmsim::detail {

Expectations read_expect(YamlMap m);
void write_expect(std::ostream& os, const Expectations& e);  // nothing if empty
// Every pair names two drones of the scenario, every link two flying ones.
void check_expect(const Scenario& s, const ValidationFailure& fail);

}  // namespace swarmsim::detail
