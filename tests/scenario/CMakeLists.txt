# Scenario format: strict loading, validation errors, round trip, shipped files, `swarm check`.
swarmsim_add_test(scenario_tests
  SOURCES scenario_errors_test.cpp scenario_roundtrip_test.cpp scenario_shipped_test.cpp scenario_hostile_test.cpp
  LIBS swarmsim_scenario
  LABELS scenario)

swarmsim_add_test(scenario_cli_tests
  SOURCES scenario_cli_test.cpp
  LABELS scenario)
target_compile_definitions(scenario_cli_tests PRIVATE SWARM_EXE="$<TARGET_FILE:swarm>")
add_dependencies(scenario_cli_tests swarm)
